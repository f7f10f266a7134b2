// A wake plugin whose near-wake cut-off is declared as a plain real in
// seconds (s.real(..., "s")) instead of with ParameterSpec::age: in optimize
// the ages come in periods T and are compared against it as if they were
// seconds. The kit's age_thresholds_are_declared_as_ages must fail it.
#include "kitewake/kernels/shedding.hpp"
#include "kitewake/kernels/vortex_dipole.hpp"
#include "kitewake/plugin/registration.hpp"

namespace {
using namespace kitewake;
class AgeInSeconds final : public ElementWakeModelT<AgeInSeconds> {
 public:
  explicit AgeInSeconds(const Parameters& p) : cutoff_(p.get_real("near_wake_time")) {}
  static ParameterSpec parameters() {
    ParameterSpec s("Test-only: an age threshold declared as a real in seconds.");
    s.real("near_wake_time", 1.0, "s", "The own wake is ignored below this age.").at_least(0);
    return s;
  }
  ElementForm element_form(const ElementTag& t) const override {
    return t.own_wake && t.age < cutoff_ ? ElementForm::ignored : ElementForm::dipole;
  }
  template <class S>
  Vec3<S> velocity(const Vec3<S>& at, const WakeElement<S>& e, ElementForm) const {
    return kernels::dipole_element_velocity(at, e, 0.0);
  }
  template <class S>
  WakeElement<S> shed_element(const SheddingInput<S>& in) const {
    return kernels::shed_trailing_element(in, 0.785);
  }

 private:
  double cutoff_;
};
}  // namespace

KITEWAKE_PLUGIN_LIBRARY(registrar) {
  registrar.add<AgeInSeconds>("age_in_seconds", "0.0.1", "Test-only: an age threshold in seconds");
}
