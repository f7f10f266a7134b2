#pragma once
// `far` convection (paper B Eq. 32): the free stream plus the far-wake induced
// velocity at the wing at the moment of shedding. Paper B Sect. 4.2 finds it
// the closest of the three to the DUST free-vortex wake.

#include "kitewake/interfaces/convection_law.hpp"
#include "kitewake/params/parameter_spec.hpp"
#include "kitewake/params/value.hpp"

namespace kitewake::plugins {

class FarConvection final : public ConvectionLawT<FarConvection> {
 public:
  explicit FarConvection(const Parameters&) {}
  static ParameterSpec parameters() {
    return ParameterSpec("u_conv = u_inf + u_i^f(q_i) at shedding (paper B Eq. 32).");
  }
  template <class S>
  Vec3<S> velocity(const ConvectionInput<S>& in) const {
    return in.wind + in.induced;
  }
};

}  // namespace kitewake::plugins
