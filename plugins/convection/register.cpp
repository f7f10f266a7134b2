// The convection-law plugins of paper B Sect. 4.2.
#include "far_convection.hpp"
#include "free_convection.hpp"
#include "kitewake/plugin/registration.hpp"
#include "near_convection.hpp"

KITEWAKE_PLUGIN_LIBRARY(registrar) {
  using namespace kitewake::plugins;
  registrar.add<FreeConvection>("free", "1.0.0", "Wake convected with the free-stream wind (paper B Eq. 31)");
  registrar.add<FarConvection>("far", "1.0.0",
                               "Free stream plus the far-wake induction at shedding (paper B Eq. 32)");
  registrar.add<NearConvection>("near", "1.0.0",
                                "Free stream less the near-wake self-induction (paper B Eq. 33)");
}
