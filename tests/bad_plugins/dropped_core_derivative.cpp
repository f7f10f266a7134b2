// A vortex-loop wake with a viscous core whose core factor loses its
// derivative in the AD types: f = 1 - exp(-r^2 / r_c^2) is computed from the
// value of r alone, so values agree with double everywhere and derivatives
// only where f is 1 to round-off, a few core radii and more from the element.
// The conformance kit must fail on it whatever it is called: the library
// registers it under two names.
#include <cmath>

#include "kitewake/kernels/shedding.hpp"
#include "kitewake/kernels/vortex_loop.hpp"
#include "kitewake/plugin/registration.hpp"

namespace {
using namespace kitewake;
class DroppedCoreDerivative final : public ElementWakeModelT<DroppedCoreDerivative> {
 public:
  explicit DroppedCoreDerivative(const Parameters& p) : rc_(p.get_real("core_radius")) {}
  static ParameterSpec parameters() {
    ParameterSpec s("Test-only: a core factor without its derivative");
    s.real("core_radius", 2.0, "m", "Core radius r_c of the factor 1 - exp(-r^2 / r_c^2).").above(0);
    return s;
  }
  ElementForm element_form(const ElementTag&) const override { return ElementForm::loop; }
  template <class S>
  Vec3<S> velocity(const Vec3<S>& at, const WakeElement<S>& e, ElementForm) const {
    const Vec3<S> d = at - e.position;
    const double r2 = value_of(dot(d, d));  // the bug: a double, so the factor is a constant
    const double factor = 1.0 - std::exp(-r2 / (rc_ * rc_));
    return kernels::loop_element_velocity(at, e) * factor;
  }
  template <class S>
  WakeElement<S> shed_element(const SheddingInput<S>& in) const {
    return kernels::shed_trailing_element(in, 0.785);
  }

 private:
  double rc_;
};
}  // namespace

KITEWAKE_PLUGIN_LIBRARY(registrar) {
  registrar.add<DroppedCoreDerivative>("dropped_core_derivative", "0.0.1", "Test-only: core factor without derivative");
  registrar.add<DroppedCoreDerivative>("renamed_copy", "0.0.1", "Test-only: the same plugin under another name");
}
