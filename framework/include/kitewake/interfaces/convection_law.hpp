#pragma once
// Wake convection law: the velocity with which a wake element, once shed, is
// carried downstream (rigid convection, paper B Eq. 21). The velocity is fixed
// at the moment of shedding; the plugins `free`, `far` and `near` implement
// paper B Eq. 31, 32 and 33.

#include "kitewake/core/scalar.hpp"
#include "kitewake/core/vec3.hpp"
#include "kitewake/interfaces/component.hpp"

namespace kitewake {

// What the shedding wing sees at the moment an element is shed.
template <class S>
struct ConvectionInput {
  Vec3<S> wind;              // free-stream wind u_inf at the wing
  Vec3<S> induced;           // induced velocity u_i^f at the wing (Eq. 32)
  S lift_coefficient{};      // C_L of the wing
  S airspeed{};              // |u_a| of the wing
  double aspect_ratio = 0;   // AR of the wing
  double span_efficiency = 1;  // e (paper B Eq. 29)
};

class KITEWAKE_API ConvectionLaw : public Component {
 public:
  ComponentKind kind() const final { return ComponentKind::convection; }
#define KITEWAKE_CONVECTION_VIRTUAL(S) \
  virtual Vec3<S> convection_velocity(const ConvectionInput<S>& in) const = 0;
  KITEWAKE_FOR_EACH_SCALAR(KITEWAKE_CONVECTION_VIRTUAL)
#undef KITEWAKE_CONVECTION_VIRTUAL
};

// What a plugin author derives from: one template `velocity<S>(in)` in the
// derived class serves every scalar type.
template <class Derived>
class ConvectionLawT : public ConvectionLaw {
 public:
#define KITEWAKE_CONVECTION_OVERRIDE(S)                                                       \
  Vec3<S> convection_velocity(const ConvectionInput<S>& in) const override {                \
    return call_plugin(*this, "convection_velocity",                                          \
                       [&] { return static_cast<const Derived&>(*this).template velocity<S>(in); }); \
  }
  KITEWAKE_FOR_EACH_SCALAR(KITEWAKE_CONVECTION_OVERRIDE)
#undef KITEWAKE_CONVECTION_OVERRIDE
};

}  // namespace kitewake
