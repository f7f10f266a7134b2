// A complete out-of-tree wake plugin: `smoothed_dipole`, the continuous
// vortex-dipole wake (paper B Eq. 24-27) with an optional smoothing length
// delta that removes the 1/r^3 singularity at the element (a Rosenhead-Moore
// style core, as vortex-particle codes use):
//
//   u'(p) = 1/(4 pi) [3 r (r . m) - m (|r|^2 + delta^2)] / (|r|^2 + delta^2)^(5/2),
//   r = p - q_v,   m = -Gamma w e_n.
//
// The moment points along -e_n: the element is the far field of a vortex loop
// whose circulation gives downwash (-e_n) between the wing tips; see
// docs/writing-a-plugin.md. With delta = 0 this is the plain dipole.
//
// Build it against an installed kitewake:
//   cmake -S . -B build -DCMAKE_PREFIX_PATH=<kitewake prefix> && cmake --build build

#include <numbers>

#include "kitewake/kernels/shedding.hpp"
#include "kitewake/plugin/registration.hpp"

namespace {

using namespace kitewake;

class SmoothedDipole final : public ElementWakeModelT<SmoothedDipole> {
 public:
  explicit SmoothedDipole(const Parameters& p)
      : delta_(p.get_real("smoothing_length")),
        separation_(p.get_real("separation_factor")),
        near_wake_(p.get_real("near_wake_cutoff")) {}

  // Every parameter with its type, unit, default, range and doc, in one place.
  static ParameterSpec parameters() {
    ParameterSpec s("Continuous vortex-dipole wake with a smoothing length.");
    s.real("smoothing_length", 0.0, "m", "Smoothing length delta; 0 gives the plain dipole.").at_least(0);
    s.real("separation_factor", std::numbers::pi / 4, "1",
           "Distance between the trailing filaments as a fraction of the span.")
        .above(0)
        .at_most(1);
    s.age("near_wake_cutoff", 0.0,
          "Own-wake elements younger than this are ignored (the near wake T of paper B Eq. 19).")
        .at_least(0);
    return s;
  }

  ElementForm element_form(const ElementTag& tag) const override {
    if (tag.own_wake && tag.age < near_wake_) return ElementForm::ignored;
    return ElementForm::dipole;
  }

  // The smoothing length can be differentiated by (optimize.sensitivities:
  // [wake.smoothing_length]): the optimizer then passes its value in.
  std::vector<CarriedSetting> carried_settings() const override {
    return {{"smoothing_length", "m", delta_}};
  }

  // Induced velocity per unit wake length; one template serves double and the
  // AD types, so the optimizer gets exact derivatives. The first form uses
  // the plugin's own delta, the second the carried one.
  template <class S>
  Vec3<S> velocity(const Vec3<S>& at, const WakeElement<S>& e, ElementForm) const {
    return smoothed(at, e, delta_);
  }
  template <class S>
  Vec3<S> velocity(const Vec3<S>& at, const WakeElement<S>& e, ElementForm, std::span<const S> carried) const {
    return smoothed(at, e, carried[0]);
  }

  template <class S>
  WakeElement<S> shed_element(const SheddingInput<S>& in) const {
    return kernels::shed_trailing_element(in, separation_);
  }

 private:
  // D: double, or the scalar type when the optimizer differentiates by delta.
  template <class S, class D>
  static Vec3<S> smoothed(const Vec3<S>& at, const WakeElement<S>& e, const D& delta) {
    const Vec3<S> r = at - e.position;
    const Vec3<S> m = e.normal * (-e.circulation * e.width);
    const S r2 = dot(r, r) + delta * delta;
    using std::sqrt;
    const S inv5 = 1.0 / (r2 * r2 * sqrt(r2));
    return (r * (3.0 * dot(r, m)) - m * r2) * (inv5 / (4.0 * std::numbers::pi));
  }

  double delta_, separation_, near_wake_;
};

}  // namespace

KITEWAKE_PLUGIN_LIBRARY(registrar) {
  registrar.add<SmoothedDipole>("smoothed_dipole", "1.0.0",
                                "Example: continuous vortex-dipole wake with a smoothing length");
}
