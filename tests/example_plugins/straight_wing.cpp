// Test-only steady wake plugin `test_straight_wing`: the elliptic wing in
// straight flight, the small-kappa_0 limit of paper T (Sect. 3.4, Eq. 43 with
// the far-wake term gone): G = 1 / (C_D0 / C_L + C_L / (pi AR)), axial
// induction from the near-wake downwash angle C_L / (pi AR) times the wing
// speed ratio, no radial induction. It exercises the steady-wake conformance
// suite until the real paper T plugins exist.

#include <numbers>

#include "kitewake/plugin/registration.hpp"

namespace {

using namespace kitewake;

class StraightWing final : public SteadyWakeModelT<StraightWing> {
 public:
  explicit StraightWing(const Parameters&) {}
  static ParameterSpec parameters() { return ParameterSpec("Straight-flight elliptic wing (test-only)."); }

  template <class S>
  SteadyInduction<S> induction(const SteadyOperatingPoint<S>& op) const {
    const S cl = op.lift_coefficient;
    const S near = cl / (std::numbers::pi * op.aspect_ratio);
    // The orbit's lambda, or the equilibrium's G.
    const S g = value_of(op.wing_speed_ratio) > 0 ? op.wing_speed_ratio : S(1.0 / (op.parasitic_drag / cl + near));
    SteadyInduction<S> r;
    r.glide_ratio = g;
    r.torsional_parameter = g;
    r.axial_induction = near * g;  // all of it near wake
    r.radial_induction = S(0.0);
    r.near_axial_induction = near * g;
    return r;
  }
};

}  // namespace

KITEWAKE_PLUGIN_LIBRARY(registrar) {
  registrar.add<StraightWing>("test_straight_wing", "0.1.0",
                              "Test-only: steady induction of an elliptic wing in straight flight");
}
