#pragma once
// Kite dynamics: a DAE  F(xdot, x, u, z, theta, w) = 0  (paper B Eq. 1), with
// the induced velocity w_i at each wing as an input so a wake model can be
// coupled by the simulation engine or lifted as algebraic variables by the
// optimal-control transcription (paper B Sect. 5.4).
//
// The layout names every variable with its bounds and scale; the residual,
// the path constraints and the outputs are templated on the scalar type and
// served for every type of the closed set, so the transcription gets exact
// Jacobians and Hessians per block.

#include <limits>
#include <span>
#include <string>
#include <vector>

#include "kitewake/core/scalar.hpp"
#include "kitewake/core/vec3.hpp"
#include "kitewake/interfaces/component.hpp"

namespace kitewake {

struct VariableInfo {
  std::string name;  // e.g. "q1.x"
  std::string unit;  // SI unit
  double lower = -std::numeric_limits<double>::infinity();
  double upper = std::numeric_limits<double>::infinity();
  double scale = 1.0;    // typical magnitude, for NLP scaling
  double nominal = 0.0;  // a typical value (initial guesses, conformance tests)
  // A homotopy-only variable (e.g. a fictitious force): the optimizer uses it
  // to reach a first feasible point and then fixes it at zero.
  bool homotopy = false;
  // For a parameter (theta): the plugin setting it carries (e.g. "wind_speed"),
  // with lower = upper = nominal = the setting's value. The optimizer holds it
  // there, and `optimize.sensitivities: [dynamics.wind_speed]` differentiates
  // the optimum by it; it is not a design parameter. Empty: a design parameter.
  std::string setting;
};

// Geometry and aerodynamics of one wing, as the wake needs them.
struct WingInfo {
  std::string name;
  double span = 0;             // b
  double aspect_ratio = 0;     // AR
  double span_efficiency = 1;  // e
  int position_index = -1;     // index of q_i.x in the state vector (q_i.y, q_i.z follow)
  // Roles of the layout, so that the commands need no names: the states
  // holding the wing's C_L and roll psi (orbit.csv, `simulate`'s trajectory
  // format) and the output holding its airspeed (summary.json); -1: none.
  int lift_coefficient_index = -1;
  int roll_index = -1;
  int airspeed_output = -1;
};

struct DaeLayout {
  std::vector<VariableInfo> states;      // x (the DAE also receives xdot, same layout)
  std::vector<VariableInfo> controls;    // u
  std::vector<VariableInfo> algebraics;  // z
  std::vector<VariableInfo> parameters;  // theta: design parameters
  std::vector<std::string> residuals;    // names of the rows of F; states + algebraics many
  std::vector<std::string> path_constraints;  // names of h >= 0
  std::vector<std::string> outputs;           // names of scalar outputs (e.g. tether force)
  std::vector<std::string> output_units;      // their SI units, in the same order (empty: not given)
  // Position-level holonomic constraints, as length errors in m (|r| - l):
  // what the index reduction no longer enforces, monitored as drift.
  std::vector<std::string> invariants;
  std::vector<WingInfo> wings;                // the wake sources, in order
  // The state index of the x of the point the wings' tethers leave from when
  // it moves (the dual kite's junction node: the moving anchor of orbit.csv);
  // -1: the ground station.
  int anchor_position_index = -1;
  // The output that is the main tether's force (summary.json's
  // avg_tether_force_N, which sweeps tabulate and plot); -1: none.
  int tether_force_output = -1;
  // A reeling tether (pumping operation): the states holding the tether
  // length and its reel-out speed (the pumping plots of `optimize`); -1: a
  // tether of fixed length.
  int tether_length_index = -1;
  int reel_speed_index = -1;
  // Role reversal (paper B Eq. 60): state i at t = T matches state symmetry[i]
  // at t = 0. Empty when the model has no such symmetry.
  std::vector<int> symmetry;
  // The same for the controls: over the second half of a role-reversal loop
  // the controls are those of the first half with control i taking the value
  // of control control_symmetry[i] (used to replay a loop open-loop).
  std::vector<int> control_symmetry;
};

template <class S>
struct DaeArguments {
  double time = 0;
  std::span<const S> xdot, x, u, z, theta;
  std::span<const Vec3<S>> induced;  // w_i at each wing, layout().wings.size() many
};

// What the wake needs from each wing at an instant.
template <class S>
struct WingState {
  Vec3<S> position;        // q_i
  Vec3<S> velocity;        // dq_i/dt
  Vec3<S> apparent_wind;   // u_a,i (Eq. 11)
  Vec3<S> lift_direction;  // unit vector along F_L,i
  Vec3<S> wind;            // free-stream wind at the wing
  S lift_coefficient{};    // C_L,i
};

class KITEWAKE_API KiteDynamics : public Component {
 public:
  ComponentKind kind() const final { return ComponentKind::dynamics; }
  virtual const DaeLayout& layout() const = 0;
#define KITEWAKE_DYNAMICS_VIRTUALS(S)                                                       \
  /* F: layout().residuals.size() values */                                             \
  virtual void residual(const DaeArguments<S>& a, std::span<S> out) const = 0;           \
  /* h >= 0: layout().path_constraints.size() values */                                  \
  virtual void path_constraints(const DaeArguments<S>& a, std::span<S> out) const = 0;   \
  /* layout().outputs.size() values */                                                   \
  virtual void outputs(const DaeArguments<S>& a, std::span<S> out) const = 0;            \
  /* one per wing */                                                                      \
  virtual void wing_states(const DaeArguments<S>& a, std::span<WingState<S>> out) const = 0;
  KITEWAKE_FOR_EACH_SCALAR(KITEWAKE_DYNAMICS_VIRTUALS)
#undef KITEWAKE_DYNAMICS_VIRTUALS
  // layout().invariants.size() values; for monitoring only (double).
  virtual void invariants(std::span<const double> x, std::span<const double> theta, std::span<double> out) const {
    (void)x, (void)theta, (void)out;
  }
  // An initial guess for periodic optimal control: x, u, z and theta at
  // `phase` in [0, 1) of one loop of guess_loop_period() seconds. The model
  // knows what a sensible orbit is (paper B's circular guess for dual_kite).
  // Returns false if the model offers none.
  virtual bool periodic_guess(double phase, std::span<double> x, std::span<double> u, std::span<double> z,
                              std::span<double> theta) const {
    (void)phase, (void)x, (void)u, (void)z, (void)theta;
    return false;
  }
  virtual double guess_loop_period() const { return 0; }
};

// What a plugin author derives from: four templates in the derived class,
//   template <class S> void dae_residual(const DaeArguments<S>&, std::span<S>) const;
//   template <class S> void dae_path_constraints(const DaeArguments<S>&, std::span<S>) const;
//   template <class S> void dae_outputs(const DaeArguments<S>&, std::span<S>) const;
//   template <class S> void dae_wing_states(const DaeArguments<S>&, std::span<WingState<S>>) const;
template <class Derived>
class KiteDynamicsT : public KiteDynamics {
 public:
#define KITEWAKE_DYNAMICS_OVERRIDES(S)                                                                        \
  void residual(const DaeArguments<S>& a, std::span<S> out) const override {                                \
    call_plugin(*this, "residual", [&] { static_cast<const Derived&>(*this).template dae_residual<S>(a, out); }); \
  }                                                                                                         \
  void path_constraints(const DaeArguments<S>& a, std::span<S> out) const override {                        \
    call_plugin(*this, "path_constraints",                                                                  \
                [&] { static_cast<const Derived&>(*this).template dae_path_constraints<S>(a, out); });      \
  }                                                                                                         \
  void outputs(const DaeArguments<S>& a, std::span<S> out) const override {                                 \
    call_plugin(*this, "outputs", [&] { static_cast<const Derived&>(*this).template dae_outputs<S>(a, out); });   \
  }                                                                                                         \
  void wing_states(const DaeArguments<S>& a, std::span<WingState<S>> out) const override {                  \
    call_plugin(*this, "wing_states",                                                                       \
                [&] { static_cast<const Derived&>(*this).template dae_wing_states<S>(a, out); });           \
  }
  KITEWAKE_FOR_EACH_SCALAR(KITEWAKE_DYNAMICS_OVERRIDES)
#undef KITEWAKE_DYNAMICS_OVERRIDES
};

}  // namespace kitewake
