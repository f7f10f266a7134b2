#include "ipopt_backend.hpp"
#include "kitewake/plugin/registration.hpp"

KITEWAKE_PLUGIN_LIBRARY(registrar) {
  registrar.add<kitewake::solvers::IpoptBackend>("ipopt", "1.0.0",
                                                 "Ipopt interior-point NLP solver (MUMPS)");
}
