// A steady wake plugin that returns paper T's equilibrium whatever wing speed
// ratio the orbit has (it ignores SteadyOperatingPoint::wing_speed_ratio):
// at lambda = G it agrees with the equilibrium, so only the kit's check away
// from G can fail it. Otherwise Gaunaa's far wake (paper T Eq. 53).
#include "kitewake/interfaces/wake_model.hpp"
#include "kitewake/kernels/trevisi_wake.hpp"
#include "kitewake/plugin/registration.hpp"

namespace {

using namespace kitewake;

class IgnoresSpeedRatio final : public SteadyWakeModelT<IgnoresSpeedRatio> {
 public:
  explicit IgnoresSpeedRatio(const Parameters&) {}
  static ParameterSpec parameters() { return ParameterSpec("Test-only: ignores the orbit's wing speed ratio."); }
  template <class S>
  SteadyInduction<S> induction(const SteadyOperatingPoint<S>& op) const {
    namespace t = kernels::trevisi;
    const auto r = t::gaunaa_model(op.lift_coefficient, op.inverse_turning_ratio, op.aspect_ratio, op.parasitic_drag,
                                   t::ClosureOptions{});
    return {r.a_z, r.a_r, r.glide_ratio, r.lambda0, r.glide_ratio * op.lift_coefficient / (t::pi * op.aspect_ratio)};
  }
};

}  // namespace

KITEWAKE_PLUGIN_LIBRARY(registrar) {
  registrar.add<IgnoresSpeedRatio>("ignores_speed_ratio", "0.0.1", "Test-only: steady wake blind to lambda");
}
