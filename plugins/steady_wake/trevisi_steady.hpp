#pragma once
// `trevisi_steady`: the steady vortex-wake model of paper T as an algebraic
// induction model: near wake (Sect. 3, induced drag Eq. 33 ~ C_L^2/(pi AR)),
// far wake as two semi-infinite ring cascades (Sect. 4.1, exact sums Eq. 36-37
// or the fit Eq. 38; radial induction A5-A6 or A7-A8), and the closure for
// lambda_0 (explicit Eq. 44-49 or implicit Eq. 50-52).

#include "kitewake/interfaces/wake_model.hpp"
#include "kitewake/kernels/trevisi_wake.hpp"
#include "kitewake/params/parameter_spec.hpp"
#include "kitewake/params/value.hpp"

namespace kitewake::plugins {

class TrevisiSteady final : public SteadyWakeModelT<TrevisiSteady> {
 public:
  explicit TrevisiSteady(const Parameters& p)
      : exact_(p.get_string("far_wake") == "exact"), implicit_(p.get_string("closure") == "implicit") {
    opt_.tolerance = p.get_real("tolerance");
    opt_.max_iterations = static_cast<int>(p.get_int("max_iterations"));
  }
  static ParameterSpec parameters() {
    ParameterSpec s("Paper T: near wake plus far-wake ring cascades with a closure for lambda_0.");
    s.enumeration("far_wake", {"fit", "exact"}, "fit",
                  "Far-wake sums: the fits Eq. 38 and A7, or the exact summations Eq. 36-37 and A5-A6.");
    s.enumeration("closure", {"implicit", "explicit"}, "implicit",
                  "Closure for lambda_0: implicit (Eq. 50-52, iterated) or explicit (Eq. 44-49, lambda_0 = G_0).");
    s.real("tolerance", 1e-13, "1", "Relative convergence tolerance of the implicit closure.").above(0).below(1e-3);
    s.integer("max_iterations", 500, "Iteration limit of the implicit closure.").at_least(1);
    return s;
  }
  template <class S>
  SteadyInduction<S> induction(const SteadyOperatingPoint<S>& op) const {
    namespace t = kernels::trevisi;
    const S& cl = op.lift_coefficient;
    const S& k0 = op.inverse_turning_ratio;
    t::SteadyResult<S> r;
    if (value_of(op.wing_speed_ratio) > 0)
      r = t::closure_at_speed_ratio(cl, k0, op.aspect_ratio, op.wing_speed_ratio, exact_, implicit_, opt_);
    else
      r = implicit_ ? t::implicit_closure(cl, k0, op.aspect_ratio, op.parasitic_drag, exact_, opt_)
                    : t::explicit_closure(cl, k0, op.aspect_ratio, op.parasitic_drag, exact_);
    return {r.a_z, r.a_r, r.glide_ratio, r.lambda0, r.glide_ratio * cl / (t::pi * op.aspect_ratio)};
  }

 private:
  bool exact_, implicit_;
  kernels::trevisi::ClosureOptions opt_;
};

}  // namespace kitewake::plugins
