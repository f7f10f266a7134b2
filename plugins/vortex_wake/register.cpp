// The continuous vortex wakes of paper B Sect. 3.
#include "hybrid_wake.hpp"
#include "kitewake/plugin/registration.hpp"
#include "single_form_wake.hpp"

KITEWAKE_PLUGIN_LIBRARY(registrar) {
  using namespace kitewake::plugins;
  registrar.add<VortexLoopWake>("vortex_loop", "1.0.0", "Continuous vortex-loop wake (paper B Sect. 3.1)");
  registrar.add<VortexDipoleWake>("vortex_dipole", "1.0.0", "Continuous vortex-dipole wake (paper B Sect. 3.2)");
  registrar.add<HybridWake>("hybrid", "1.0.0", "Hybrid loop-dipole wake (paper B Sect. 3.3, Eq. 28)");
}
