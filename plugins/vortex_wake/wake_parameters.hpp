#pragma once
// Parameters shared by the continuous vortex wakes of paper B Sect. 3.

#include <numbers>
#include <vector>

#include "kitewake/interfaces/wake_model.hpp"

#include "kitewake/params/parameter_spec.hpp"
#include "kitewake/params/value.hpp"

namespace kitewake::plugins {

struct VortexWakeParameters {
  double separation_factor;  // trailing-filament separation / span
  double core_radius;        // m; 0: singular kernels, as in the paper
  double near_wake_time;     // T of Eq. 19: own-wake elements younger than this are ignored

  explicit VortexWakeParameters(const Parameters& p)
      : separation_factor(p.get_real("separation_factor")),
        core_radius(p.get_real("core_radius")),
        near_wake_time(p.get_real("near_wake_time")) {}

  // The core radius can be differentiated by (optimize.sensitivities:
  // [wake.core_radius]): the element velocities take it as their `carried[0]`.
  static constexpr int kCoreRadius = 0;
  std::vector<CarriedSetting> carried() const { return {{"core_radius", "m", core_radius}}; }

  static void declare(ParameterSpec& s) {
    s.real("separation_factor", std::numbers::pi / 4, "1",
           "Distance between the two trailing (tip) filaments as a fraction of the span b: "
           "pi/4 for the rolled-up tip vortices of an elliptic wing (paper B Sect. 3.1); "
           "AWEbox uses 0.8.")
        .above(0)
        .at_most(1);
    s.real("core_radius", 0.0, "m",
           "Optional core radius of the filaments (algebraic cut-off); 0 leaves the kernels "
           "singular as in paper B.")
        .at_least(0);
    s.age("near_wake_time", 0.0,
           "T of paper B Eq. 19: the wing ignores its own wake younger than T (that near wake "
           "is the induced-drag term of Eq. 14).")
        .at_least(0);
  }
};

}  // namespace kitewake::plugins
