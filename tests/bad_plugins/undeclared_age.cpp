// A wake plugin whose core grows with the element's age (WakeElement::age)
// but which does not say so (reads_element_age() stays false): optimize
// would then give its rows no derivative by T, and every value and
// derivative check passes. The kit's element_age_is_read_only_when_declared
// must fail it.
#include <cmath>

#include "kitewake/kernels/shedding.hpp"
#include "kitewake/kernels/vortex_dipole.hpp"
#include "kitewake/plugin/registration.hpp"

namespace {
using namespace kitewake;
class UndeclaredAge final : public ElementWakeModelT<UndeclaredAge> {
 public:
  explicit UndeclaredAge(const Parameters&) {}
  static ParameterSpec parameters() { return ParameterSpec("Test-only: a core that grows with an undeclared age."); }
  ElementForm element_form(const ElementTag&) const override { return ElementForm::dipole; }
  template <class S>
  Vec3<S> velocity(const Vec3<S>& at, const WakeElement<S>& e, ElementForm) const {
    using std::sqrt;
    return kernels::dipole_element_velocity(at, e, sqrt(S(1.0) + e.age));
  }
  template <class S>
  WakeElement<S> shed_element(const SheddingInput<S>& in) const {
    return kernels::shed_trailing_element(in, 0.785);
  }
};
}  // namespace

KITEWAKE_PLUGIN_LIBRARY(registrar) {
  registrar.add<UndeclaredAge>("undeclared_age", "0.0.1", "Test-only: reads the element age without declaring it");
}
