#pragma once
// `vortex_dipole`: the continuous vortex-dipole wake (paper B Sect. 3.2, Eq. 24-27).

#include "kitewake/kernels/shedding.hpp"
#include "kitewake/kernels/vortex_dipole.hpp"
#include "wake_parameters.hpp"

namespace kitewake::plugins {

class VortexDipoleWake final : public ElementWakeModelT<VortexDipoleWake> {
 public:
  explicit VortexDipoleWake(const Parameters& p) : p_(p) {}
  static ParameterSpec parameters() {
    ParameterSpec s("Every element is a vortex dipole, the far field of the loop element "
                    "(paper B Eq. 24-27; moment -Gamma w e_n, see kernels/vortex_dipole.hpp).");
    VortexWakeParameters::declare(s);
    return s;
  }
  ElementForm element_form(const ElementTag& t) const override {
    return t.own_wake && t.age < p_.near_wake_time ? ElementForm::ignored : ElementForm::dipole;
  }
  template <class S>
  Vec3<S> velocity(const Vec3<S>& at, const WakeElement<S>& e, ElementForm) const {
    return kernels::dipole_element_velocity(at, e, p_.core_radius);
  }
  template <class S>
  WakeElement<S> shed_element(const SheddingInput<S>& in) const {
    return kernels::shed_trailing_element(in, p_.separation_factor);
  }

 private:
  VortexWakeParameters p_;
};

}  // namespace kitewake::plugins
