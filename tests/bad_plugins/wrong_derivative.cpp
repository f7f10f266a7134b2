// A wake plugin whose AD instantiations are wrong: it treats the field point
// as a constant for the dual types, so its values agree with double but its
// derivatives do not. The conformance kit must fail on it (the kit can fail).
#include "kitewake/kernels/shedding.hpp"
#include "kitewake/plugin/registration.hpp"

namespace {
using namespace kitewake;
class WrongDerivative final : public ElementWakeModelT<WrongDerivative> {
 public:
  explicit WrongDerivative(const Parameters&) {}
  static ParameterSpec parameters() { return ParameterSpec("wrong derivatives"); }
  ElementForm element_form(const ElementTag&) const override { return ElementForm::dipole; }
  template <class S>
  Vec3<S> velocity(const Vec3<S>& at, const WakeElement<S>& e, ElementForm) const {
    const Vec3<S> frozen = vec3_cast<S>(value_of(at));  // drops d/d(at): the bug
    const Vec3<S> r = frozen - e.position;
    const S r2 = dot(r, r);
    using std::sqrt;
    return e.normal * (e.circulation * e.width / (r2 * sqrt(r2)));
  }
  template <class S>
  WakeElement<S> shed_element(const SheddingInput<S>& in) const {
    return kernels::shed_trailing_element(in, 0.785);
  }
};
}  // namespace

KITEWAKE_PLUGIN_LIBRARY(registrar) {
  registrar.add<WrongDerivative>("wrong_derivative", "0.0.1", "Test-only: wrong AD derivatives");
}
