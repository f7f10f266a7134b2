#pragma once
// `vortex_loop` and `vortex_dipole`: wakes whose every element (past the
// wing's own near wake, tau < T of paper B Eq. 19) has one form, the
// continuous vortex loop (Sect. 3.1, Eq. 23, App. A) or the continuous vortex
// dipole (Sect. 3.2, Eq. 24-27; moment -Gamma w e_n, see kernels/vortex_dipole.hpp).

#include "kitewake/kernels/shedding.hpp"
#include "kitewake/kernels/vortex_dipole.hpp"
#include "kitewake/kernels/vortex_loop.hpp"
#include "wake_parameters.hpp"

namespace kitewake::plugins {

template <ElementForm Form>
class SingleFormWake final : public ElementWakeModelT<SingleFormWake<Form>> {
 public:
  explicit SingleFormWake(const Parameters& p) : p_(p) {}
  static ParameterSpec parameters() {
    ParameterSpec s(Form == ElementForm::loop
                        ? "Every element is an infinitesimal rectangular vortex loop (paper B Eq. 23, App. A)."
                        : "Every element is a vortex dipole, the far field of the loop element (paper B Eq. 24-27; "
                          "moment -Gamma w e_n, see kernels/vortex_dipole.hpp).");
    VortexWakeParameters::declare(s);
    return s;
  }
  ElementForm element_form(const ElementTag& t) const override {
    return t.own_wake && t.age < p_.near_wake_time ? ElementForm::ignored : Form;
  }
  std::vector<CarriedSetting> carried_settings() const override { return p_.carried(); }
  bool reads_element_age() const override { return p_.reads_age(); }
  template <class S>
  Vec3<S> velocity(const Vec3<S>& at, const WakeElement<S>& e, ElementForm) const {
    return p_.reads_age() ? velocity_with_core(at, e, p_.core_at(p_.core_radius, e.age))
                           : velocity_with_core(at, e, p_.core_radius);
  }
  template <class S>
  Vec3<S> velocity(const Vec3<S>& at, const WakeElement<S>& e, ElementForm, std::span<const S> carried) const {
    const S& r0 = carried[VortexWakeParameters::kCoreRadius];
    return velocity_with_core(at, e, p_.reads_age() ? p_.core_at(r0, e.age) : r0);
  }
  template <class S>
  WakeElement<S> shed_element(const SheddingInput<S>& in) const {
    return kernels::shed_trailing_element(in, p_.separation_factor);
  }

 private:
  template <class S, class R>
  static Vec3<S> velocity_with_core(const Vec3<S>& at, const WakeElement<S>& e, const R& core) {
    if constexpr (Form == ElementForm::loop) return kernels::loop_element_velocity(at, e, core);
    else return kernels::dipole_element_velocity(at, e, core);
  }

  VortexWakeParameters p_;
};

using VortexLoopWake = SingleFormWake<ElementForm::loop>;
using VortexDipoleWake = SingleFormWake<ElementForm::dipole>;

}  // namespace kitewake::plugins
