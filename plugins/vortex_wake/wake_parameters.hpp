#pragma once
// Parameters shared by the continuous vortex wakes of paper B Sect. 3.

#include <cmath>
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
  double core_growth;        // m^2/s: the effective viscosity of the cores' diffusion; 0: fixed cores

  explicit VortexWakeParameters(const Parameters& p)
      : separation_factor(p.get_real("separation_factor")),
        core_radius(p.get_real("core_radius")),
        near_wake_time(p.get_real("near_wake_time")),
        core_growth(p.get_real("core_growth_viscosity")) {}

  // Lamb-Oseen's constant: a diffusing line vortex's swirl peaks at
  // r_c = sqrt(4 alpha nu t) (Lamb 1932); the algebraic core of the kernels
  // peaks at r_c too, so the two agree on where the core's edge is.
  static constexpr double kLambOseen = 1.25643;
  bool reads_age() const { return core_growth > 0; }
  // The core radius of an element of age tau (s): r_c^2 = r_0^2 + 4 alpha
  // nu_t tau, the growth law of a diffusing vortex with Squire's eddy
  // viscosity nu_t (the form free-wake codes of rotors use, e.g. OLAF). R is
  // the type of r_0 (double, or S when it is carried); the result is S,
  // since the age carries T's derivative in optimize. A zero radius stays
  // zero (singular kernels, no sqrt at 0).
  template <class S, class R>
  S core_at(const R& r0, const S& age) const {
    const S r2 = S(r0 * r0) + (4.0 * kLambOseen * core_growth) * age;
    if (!(value_of(r2) > 0)) return S(0.0);
    using std::sqrt;
    return sqrt(r2);
  }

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
           "singular as in paper B. With core_growth_viscosity the radius of an element just shed.")
        .at_least(0);
    s.real("core_growth_viscosity", 0.0, "m^2/s",
           "Effective (eddy) viscosity nu_t with which every filament's core grows by diffusion: "
           "r_c^2 = core_radius^2 + 4 alpha nu_t tau at age tau in seconds (Lamb-Oseen's alpha = "
           "1.25643; nu_t is Squire's delta times air's 1.5e-5 m^2/s, of order 1 m^2/s in the "
           "atmosphere's turbulence). 0: cores that keep their radius, as in paper B.")
        .at_least(0);
    s.age("near_wake_time", 0.0,
           "T of paper B Eq. 19: the wing ignores its own wake younger than T (that near wake "
           "is the induced-drag term of Eq. 14).")
        .at_least(0);
  }
};

}  // namespace kitewake::plugins
