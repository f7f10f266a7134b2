// The steady wake models of paper T and their literature comparators.
#include "gaunaa.hpp"
#include "kitewake/plugin/registration.hpp"
#include "momentum.hpp"
#include "trevisi_steady.hpp"

KITEWAKE_PLUGIN_LIBRARY(registrar) {
  using namespace kitewake::plugins;
  registrar.add<TrevisiSteady>("trevisi_steady", "1.0.0", "Steady vortex wake of paper T (near + far wake, closures)");
  registrar.add<GaunaaSteady>("gaunaa", "1.0.0", "Gaunaa et al. far wake with paper T's near wake (paper T Eq. 53)");
  registrar.add<MomentumSteady>("momentum", "1.0.0", "Kheiri et al. momentum model on the 3D polar (paper T Eq. 54)");
}
