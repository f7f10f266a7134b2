#pragma once
// Wake representation. Two faces share the kind `wake`:
//
// * ElementWakeModel: the continuous wakes of paper B Sect. 3. The wake is a
//   trail of elements (paper B Eq. 20: centre, circulation, normal, chord);
//   the model gives one element's induced velocity per unit wake length at a
//   field point, as a function of the element state (Eq. 23, 26). The
//   induced velocity of a whole wake is the integral (or the sum, Eq. 51) of
//   these over the trail, weighted by ds = |u_a| dtau. The optimizer
//   differentiates per element, so every scalar type is served.
// * SteadyWakeModel: the algebraic induction models of paper T (a wing on a
//   steady circular orbit): induction factors from the operating point, no
//   wake history.
//
// Consumers ask for the face they need (registry.create<ElementWakeModel>);
// a model of the other face is a clear configuration error.

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "kitewake/core/scalar.hpp"
#include "kitewake/core/vec3.hpp"
#include "kitewake/interfaces/component.hpp"

namespace kitewake {

// The state of one wake element: paper B Eq. 20 plus the filament separation.
template <class S>
struct WakeElement {
  Vec3<S> position;  // q_v: centre of the element
  S circulation{};   // Gamma
  Vec3<S> normal;    // e_n: unit normal (along the lift at shedding)
  Vec3<S> chord;     // e_c: unit chord-wise direction (along u_a at shedding)
  S width{};         // distance between the two trailing filaments, (pi/4) b by default
  // Time since shedding in seconds, as a value of the scalar type: in
  // `optimize` it is the age in periods times T, a decision variable, so a
  // model whose element changes with age (a vortex core that grows by
  // diffusion) is differentiated by T through it. Only models that declare
  // reads_element_age() may read it; the discrete choices use ElementTag.
  S age{};
};

// How a model represents an element of a given age and origin.
enum class ElementForm {
  ignored,  // inside the near wake of the observing wing (tau < T, paper B Eq. 19)
  loop,     // a continuous vortex loop (Eq. 23)
  dipole,   // a continuous vortex dipole (Eq. 26)
};

// The clock element ages are read on, chosen by the consumer. `simulate` and
// `probe` count in seconds. `optimize` counts in periods T: there T is a
// decision variable and paper B's forms switch at multiples of it (Eq. 19,
// 28), so an age in periods keeps the discrete structure fixed while T moves.
enum class AgeUnit { seconds, periods };
inline std::string_view to_string(AgeUnit u) { return u == AgeUnit::seconds ? "s" : "T"; }

// Age and origin of an element relative to the observing wing. Discrete
// choices (which formula) depend on these doubles, never on AD values. A
// plugin's age thresholds are declared with ParameterSpec::age: their values
// are in the consumer's unit, the same as `age`, so they compare directly.
struct ElementTag {
  double age = 0;                   // tau: time since the element was shed, in `unit`
  bool own_wake = false;            // shed by the wing at which the velocity is wanted
  AgeUnit unit = AgeUnit::seconds;  // the consumer's clock
  ElementTag() = default;
  // Every consumer names its clock: there is no two-argument form.
  ElementTag(double age_in_unit, bool own, AgeUnit clock) : age(age_in_unit), own_wake(own), unit(clock) {}
};

// What the shedding law (paper B Eq. 22, 30) needs from the wing.
template <class S>
struct SheddingInput {
  Vec3<S> wing_position;   // q_i: aerodynamic centre of the wing
  Vec3<S> apparent_wind;   // u_a
  Vec3<S> lift_direction;  // direction of F_L (need not be normalized)
  S lift_coefficient{};    // C_L
  double span = 0;           // b
  double aspect_ratio = 0;   // AR
  double span_efficiency = 1;  // e
};

enum class WakeFace { element, steady };
// The face as the registry records it (PluginDescriptor::interface_name,
// ComponentConfig::interface_name), so the scenario's rules can check it
// before anything is constructed.
inline const char* to_string(WakeFace f) { return f == WakeFace::element ? "element wake" : "steady wake"; }

class KITEWAKE_API WakeModel : public Component {
 public:
  ComponentKind kind() const final { return ComponentKind::wake; }
  virtual WakeFace face() const = 0;
};

// A real setting of an element wake that the model can also take as a value
// of the caller's scalar type. The optimizer carries it as an NLP parameter
// when `optimize.sensitivities` names it (wake.core_radius), so the optimum
// can be differentiated by it; everywhere else the model uses its own value.
struct CarriedSetting {
  std::string name;  // the setting's key, e.g. "core_radius"
  std::string unit;  // as declared in the model's ParameterSpec
  double value = 0;  // the model's own value of it
};

class KITEWAKE_API ElementWakeModel : public WakeModel {
 public:
  WakeFace face() const final { return WakeFace::element; }
  // Which formula an element of this age and origin gets (hybrid: Eq. 28).
  virtual ElementForm element_form(const ElementTag& tag) const = 0;
  // The settings element_velocity can take as arguments, in the order of its
  // `carried` span; none by default.
  virtual std::vector<CarriedSetting> carried_settings() const { return {}; }
  // Whether element_velocity reads WakeElement::age (false by default).
  // Every consumer sets the age; optimize makes its rows depend on T only for
  // a model that says it reads it, so a model that does not keeps its sparsity.
  virtual bool reads_element_age() const { return false; }
#define KITEWAKE_ELEMENT_WAKE_VIRTUALS(S)                                                    \
  /* Induced velocity at `at` per unit wake length of element `e`; zero if ignored. */   \
  virtual Vec3<S> element_velocity(const Vec3<S>& at, const WakeElement<S>& e,            \
                                   const ElementTag& tag) const = 0;                      \
  /* The same with the carried settings' values given (carried_settings() many). */       \
  virtual Vec3<S> element_velocity(const Vec3<S>& at, const WakeElement<S>& e,            \
                                   const ElementTag& tag, std::span<const S> carried) const = 0; \
  /* The element shed by a wing in the given state (the boundary condition, Eq. 3). */   \
  virtual WakeElement<S> shed(const SheddingInput<S>& in) const = 0;
  KITEWAKE_FOR_EACH_SCALAR(KITEWAKE_ELEMENT_WAKE_VIRTUALS)
#undef KITEWAKE_ELEMENT_WAKE_VIRTUALS
};

// What a plugin author derives from. The derived class writes two templates,
//   template <class S> Vec3<S> velocity(const Vec3<S>&, const WakeElement<S>&, ElementForm) const;
//   template <class S> WakeElement<S> shed_element(const SheddingInput<S>&) const;
// and `ElementForm element_form(const ElementTag&) const`. A model that
// carries settings (carried_settings()) also writes
//   template <class S> Vec3<S> velocity(const Vec3<S>&, const WakeElement<S>&, ElementForm,
//                                       std::span<const S> carried) const;
// (usually both velocity templates call one that takes the setting's type
// as a template parameter, as kernels/vortex_loop.hpp's core radius does).
template <class Derived, class S>
concept CarriesSettings = requires(const Derived& d, const Vec3<S>& at, const WakeElement<S>& e, ElementForm f,
                                   std::span<const S> c) { d.template velocity<S>(at, e, f, c); };

template <class Derived>
class ElementWakeModelT : public ElementWakeModel {
 public:
#define KITEWAKE_ELEMENT_WAKE_OVERRIDES(S)                                                              \
  Vec3<S> element_velocity(const Vec3<S>& at, const WakeElement<S>& e,                                \
                           const ElementTag& tag) const override {                                    \
    const ElementForm form = this->element_form(tag);                                                 \
    if (form == ElementForm::ignored) return Vec3<S>{};                                               \
    return call_plugin(*this, "element_velocity",                                                     \
                       [&] { return static_cast<const Derived&>(*this).template velocity<S>(at, e, form); }); \
  }                                                                                                   \
  Vec3<S> element_velocity(const Vec3<S>& at, const WakeElement<S>& e, const ElementTag& tag,         \
                           std::span<const S> carried) const override {                               \
    const ElementForm form = this->element_form(tag);                                                 \
    if (form == ElementForm::ignored) return Vec3<S>{};                                               \
    return call_plugin(*this, "element_velocity", [&] {                                               \
      const Derived& d = static_cast<const Derived&>(*this);                                          \
      if constexpr (CarriesSettings<Derived, S>) return d.template velocity<S>(at, e, form, carried);  \
      else return d.template velocity<S>(at, e, form); /* carries none: `carried` is empty */         \
    });                                                                                               \
  }                                                                                                   \
  WakeElement<S> shed(const SheddingInput<S>& in) const override {                                    \
    return call_plugin(*this, "shed",                                                                 \
                       [&] { return static_cast<const Derived&>(*this).template shed_element<S>(in); }); \
  }
  KITEWAKE_FOR_EACH_SCALAR(KITEWAKE_ELEMENT_WAKE_OVERRIDES)
#undef KITEWAKE_ELEMENT_WAKE_OVERRIDES
};

// The operating point of a wing on a steady circular orbit (paper T).
// Two kinds: paper T's steady equilibrium (wing_speed_ratio 0: lambda = G
// from the force balance with C_D0), or an orbit with its own force balance,
// a simulated or optimized one, that gives its lambda = u_0 / v_r (then
// parasitic_drag is not used): the wake follows from the kinematics.
template <class S>
struct SteadyOperatingPoint {
  S lift_coefficient{};       // C_L
  S inverse_turning_ratio{};  // kappa_0 = (b/2) / R_0 (paper T Eq. 22)
  double aspect_ratio = 0;    // AR
  double parasitic_drag = 0;  // C_D0 (equilibrium only)
  S wing_speed_ratio{};       // lambda = u_0 / v_r of the orbit; 0: paper T's equilibrium
};

// The induction a steady model predicts at the wing, positive against the
// wind (axial) and outwards (radial), over the wind speed along the axis.
template <class S>
struct SteadyInduction {
  S axial_induction{};      // a_z: near plus far wake (paper T Eq. 46)
  S radial_induction{};     // a_r: radial induced velocity / wind speed (far wake only)
  S glide_ratio{};          // G (paper T Eq. 42, 43); lambda for a given wing speed ratio
  S torsional_parameter{};  // lambda_0 (paper T Eq. 6)
  // The part of a_z from the near wake, lambda C_L / (pi AR): the downwash of
  // the straight wing, whose induced drag a 3D polar (C_D = C_D0 + C_L^2 /
  // (pi AR e)) already contains. A consumer with such a polar adds only
  // a_z - near_axial_induction (paper T Sect. 3.4, and Gaunaa et al. on
  // counting the near wake twice).
  S near_axial_induction{};
};

class KITEWAKE_API SteadyWakeModel : public WakeModel {
 public:
  WakeFace face() const final { return WakeFace::steady; }
#define KITEWAKE_STEADY_WAKE_VIRTUAL(S) \
  virtual SteadyInduction<S> steady_induction(const SteadyOperatingPoint<S>& op) const = 0;
  KITEWAKE_FOR_EACH_SCALAR(KITEWAKE_STEADY_WAKE_VIRTUAL)
#undef KITEWAKE_STEADY_WAKE_VIRTUAL
};

template <class Derived>
class SteadyWakeModelT : public SteadyWakeModel {
 public:
#define KITEWAKE_STEADY_WAKE_OVERRIDE(S)                                                        \
  SteadyInduction<S> steady_induction(const SteadyOperatingPoint<S>& op) const override {          \
    return call_plugin(*this, "steady_induction",                                               \
                       [&] { return static_cast<const Derived&>(*this).template induction<S>(op); }); \
  }
  KITEWAKE_FOR_EACH_SCALAR(KITEWAKE_STEADY_WAKE_OVERRIDE)
#undef KITEWAKE_STEADY_WAKE_OVERRIDE
};

}  // namespace kitewake
