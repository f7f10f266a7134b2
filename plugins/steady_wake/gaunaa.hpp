#pragma once
// `gaunaa`: the far-wake model of Gaunaa et al. (2020) with paper T's near
// wake (paper T Eq. 53, G solved iteratively), a literature comparator.

#include "kitewake/interfaces/wake_model.hpp"
#include "kitewake/kernels/trevisi_wake.hpp"
#include "kitewake/params/parameter_spec.hpp"
#include "kitewake/params/value.hpp"

namespace kitewake::plugins {

class GaunaaSteady final : public SteadyWakeModelT<GaunaaSteady> {
 public:
  explicit GaunaaSteady(const Parameters& p) {
    opt_.tolerance = p.get_real("tolerance");
    opt_.max_iterations = static_cast<int>(p.get_int("max_iterations"));
  }
  static ParameterSpec parameters() {
    ParameterSpec s("Gaunaa et al. (2020) far wake, paper T Eq. 53, with paper T's near wake.");
    s.real("tolerance", 1e-13, "1", "Relative convergence tolerance of the iteration for G.").above(0).below(1e-3);
    s.integer("max_iterations", 500, "Iteration limit.").at_least(1);
    return s;
  }
  template <class S>
  SteadyInduction<S> induction(const SteadyOperatingPoint<S>& op) const {
    namespace t = kernels::trevisi;
    const S& cl = op.lift_coefficient;
    const auto r = value_of(op.wing_speed_ratio) > 0
                       ? t::gaunaa_at_speed_ratio(cl, op.inverse_turning_ratio, op.aspect_ratio, op.wing_speed_ratio)
                       : t::gaunaa_model(cl, op.inverse_turning_ratio, op.aspect_ratio, op.parasitic_drag, opt_);
    return {r.a_z, r.a_r, r.glide_ratio, r.lambda0, r.glide_ratio * cl / (t::pi * op.aspect_ratio)};
  }

 private:
  kernels::trevisi::ClosureOptions opt_;
};

}  // namespace kitewake::plugins
