#pragma once
// `momentum`: the momentum-based model of Kheiri et al. (2018) on the 3D
// polar (paper T Eq. 54), a literature comparator.

#include "kitewake/interfaces/wake_model.hpp"
#include "kitewake/kernels/trevisi_wake.hpp"
#include "kitewake/params/parameter_spec.hpp"
#include "kitewake/params/value.hpp"

namespace kitewake::plugins {

class MomentumSteady final : public SteadyWakeModelT<MomentumSteady> {
 public:
  explicit MomentumSteady(const Parameters&) {}
  static ParameterSpec parameters() {
    return ParameterSpec("Kheiri et al. (2018) momentum model, paper T Eq. 54, applied to the 3D polar.");
  }
  template <class S>
  SteadyInduction<S> induction(const SteadyOperatingPoint<S>& op) const {
    namespace t = kernels::trevisi;
    const S& cl = op.lift_coefficient;
    const auto r = value_of(op.wing_speed_ratio) > 0
                       ? t::momentum_at_speed_ratio(cl, op.inverse_turning_ratio, op.aspect_ratio, op.wing_speed_ratio)
                       : t::momentum_model(cl, op.inverse_turning_ratio, op.aspect_ratio, op.parasitic_drag);
    return {r.a_z, r.a_r, r.glide_ratio, r.lambda0, r.glide_ratio * cl / (t::pi * op.aspect_ratio)};
  }
};

}  // namespace kitewake::plugins
