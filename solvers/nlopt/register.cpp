#include "kitewake/plugin/registration.hpp"
#include "nlopt_backend.hpp"

KITEWAKE_PLUGIN_LIBRARY(registrar) {
  registrar.add<kitewake::solvers::NloptBackend>("nlopt", "1.0.0",
                                                 "NLopt local gradient-based solver (SLSQP)");
}
