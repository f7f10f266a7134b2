#pragma once
// `hybrid`: loops near the wing, dipoles further down (paper B Sect. 3.3,
// Eq. 28). For the observing wing's own wake: ignored for tau < T, loops for
// T <= tau < T_A, dipoles beyond; for the other wing's wake: loops for
// tau < T_B, dipoles beyond. T_A = T_B = infinity gives `vortex_loop`;
// T_A = T, T_B = 0 gives `vortex_dipole` (the same kernels, so exactly).

#include <limits>

#include "kitewake/core/error.hpp"
#include "kitewake/kernels/shedding.hpp"
#include "kitewake/kernels/vortex_dipole.hpp"
#include "kitewake/kernels/vortex_loop.hpp"
#include "wake_parameters.hpp"

namespace kitewake::plugins {

class HybridWake final : public ElementWakeModelT<HybridWake> {
 public:
  explicit HybridWake(const Parameters& p)
      : p_(p), own_loop_time_(p.get_real("own_loop_time")), other_loop_time_(p.get_real("other_loop_time")) {
    if (own_loop_time_ < p_.near_wake_time)
      throw InputError("own_loop_time (T_A) must be at least near_wake_time (T)");
  }
  static ParameterSpec parameters() {
    constexpr double inf = std::numeric_limits<double>::infinity();
    ParameterSpec s("Vortex loops for the first part of each wake, dipoles for the rest (paper B Eq. 28).");
    VortexWakeParameters::declare(s);
    s.age("own_loop_time", inf,
           "T_A of Eq. 28: the wing's own wake is loops for T <= tau < T_A, dipoles beyond "
           "(.inf: loops throughout).")
        .at_least(0);
    s.age("other_loop_time", inf,
           "T_B of Eq. 28: the other wing's wake is loops for tau < T_B, dipoles beyond.")
        .at_least(0);
    return s;
  }
  ElementForm element_form(const ElementTag& t) const override {
    if (t.own_wake) {
      if (t.age < p_.near_wake_time) return ElementForm::ignored;
      return t.age < own_loop_time_ ? ElementForm::loop : ElementForm::dipole;
    }
    return t.age < other_loop_time_ ? ElementForm::loop : ElementForm::dipole;
  }
  std::vector<CarriedSetting> carried_settings() const override { return p_.carried(); }
  bool reads_element_age() const override { return p_.reads_age(); }
  template <class S>
  Vec3<S> velocity(const Vec3<S>& at, const WakeElement<S>& e, ElementForm form) const {
    return p_.reads_age() ? velocity_with_core(at, e, form, p_.core_at(p_.core_radius, e.age))
                           : velocity_with_core(at, e, form, p_.core_radius);
  }
  template <class S>
  Vec3<S> velocity(const Vec3<S>& at, const WakeElement<S>& e, ElementForm form, std::span<const S> carried) const {
    const S& r0 = carried[VortexWakeParameters::kCoreRadius];
    return velocity_with_core(at, e, form, p_.reads_age() ? p_.core_at(r0, e.age) : r0);
  }
  template <class S>
  WakeElement<S> shed_element(const SheddingInput<S>& in) const {
    return kernels::shed_trailing_element(in, p_.separation_factor);
  }

 private:
  template <class S, class R>
  static Vec3<S> velocity_with_core(const Vec3<S>& at, const WakeElement<S>& e, ElementForm form, const R& core) {
    return form == ElementForm::loop ? kernels::loop_element_velocity(at, e, core)
                                     : kernels::dipole_element_velocity(at, e, core);
  }

  VortexWakeParameters p_;
  double own_loop_time_, other_loop_time_;
};

}  // namespace kitewake::plugins
