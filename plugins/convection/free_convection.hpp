#pragma once
// `free` convection (paper B Eq. 31): the wake moves with the free stream,
// no vortex-to-vortex interaction at all.

#include "kitewake/interfaces/convection_law.hpp"
#include "kitewake/params/parameter_spec.hpp"
#include "kitewake/params/value.hpp"

namespace kitewake::plugins {

class FreeConvection final : public ConvectionLawT<FreeConvection> {
 public:
  explicit FreeConvection(const Parameters&) {}
  static ParameterSpec parameters() {
    return ParameterSpec("u_conv = u_inf (paper B Eq. 31).");
  }
  template <class S>
  Vec3<S> velocity(const ConvectionInput<S>& in) const {
    return in.wind;
  }
};

}  // namespace kitewake::plugins
