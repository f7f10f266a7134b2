#pragma once
// `vortex_loop`: the continuous vortex-loop wake (paper B Sect. 3.1, Eq. 23).

#include "kitewake/kernels/shedding.hpp"
#include "kitewake/kernels/vortex_loop.hpp"
#include "wake_parameters.hpp"

namespace kitewake::plugins {

class VortexLoopWake final : public ElementWakeModelT<VortexLoopWake> {
 public:
  explicit VortexLoopWake(const Parameters& p) : p_(p) {}
  static ParameterSpec parameters() {
    ParameterSpec s("Every element is an infinitesimal rectangular vortex loop (paper B Eq. 23, App. A).");
    VortexWakeParameters::declare(s);
    return s;
  }
  ElementForm element_form(const ElementTag& t) const override {
    return t.own_wake && t.age < p_.near_wake_time ? ElementForm::ignored : ElementForm::loop;
  }
  template <class S>
  Vec3<S> velocity(const Vec3<S>& at, const WakeElement<S>& e, ElementForm) const {
    return kernels::loop_element_velocity(at, e, p_.core_radius);
  }
  template <class S>
  WakeElement<S> shed_element(const SheddingInput<S>& in) const {
    return kernels::shed_trailing_element(in, p_.separation_factor);
  }

 private:
  VortexWakeParameters p_;
};

}  // namespace kitewake::plugins
