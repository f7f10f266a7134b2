#pragma once
// The periodic optimal control problem of paper B Sect. 5-6, transcribed for
// any dynamics plugin: Radau IIA collocation (degree d) on N intervals of a
// variable period T (time transformation), periodicity or the half-period
// role reversal of Eq. 60 (from the model's symmetry map), a phase fix, the
// average of a model output as objective (Eq. 35), the model's path
// constraints (Eq. 36) and variable bounds (Table 2).
//
// With a steady wake model (paper T), its far-wake induction at the loop's
// operating point instead (kernels/steady_orbit.hpp, src/ocp/steady_wake_blocks.hpp).
//
// With induction, the wake of Sect. 5.2-5.3: M elements per wing per period
// shed at uniformly spaced times, each lifted as 13 NLP variables fixed by
// the shedding law at its interpolated state; the induced velocity at every
// wing and collocation node lifted as algebraic variables, equal to the sum
// over the elements in the window of influence (2 N_f + 1 of the loop's
// intervals) and their N_d copies convected further by whole periods
// (Eq. 48, 51, 58). The wake model decides each copy's form from its age in
// units of T and its origin, so `hybrid` with near_wake_time 1,
// own_loop_time 1, other_loop_time 2 is the paper's hybrid (T_A = T, T_B = 2T).
//
// Where this differs from paper B / AWEbox (documented in docs/validation.md):
// elements are lifted at shedding rather than carried as ring states with
// jumps (identical for rigid convection, Eq. 44: y(t) = y_shed + age u_conv,
// with far fewer variables); with role reversal each tracked element stands
// for both wings' elements (copy m of wing i's element was shed by wing
// (i + m) mod 2), so the window and the own/other rules follow the physical
// shedding wing; variable bounds hold at every collocation node.

#include <array>
#include <limits>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "kitewake/interfaces/convection_law.hpp"
#include "kitewake/interfaces/kite_dynamics.hpp"
#include "kitewake/interfaces/wake_model.hpp"
#include "kitewake/ocp/block_nlp.hpp"
#include "kitewake/ocp/radau.hpp"

namespace kitewake {

struct WindowOfInfluence;  // ocp/window_of_influence.hpp

struct OcpSettings {
  int intervals = 8;  // N over the period T
  int degree = 4;     // d
  bool role_reversal = true;  // if the model has a symmetry map
  // K: the loops the wings fly per period (paper B Sect. 7's multi-loop
  // orbit). The guess winds K times; the window of influence compares loop
  // positions, so a wing sees the elements the earlier loops shed where it
  // flies; ages, duplicates and the wake's age thresholds count periods T.
  // The loops share the period equally (T / K each, half of that per half
  // period with role reversal), their shapes are free. K = 1: one loop.
  int loops_per_period = 1;
  std::string objective_output = "tether_force";  // maximize its average
  double period_min = 1, period_max = 10;  // bounds on T (the half period with role reversal), s
  double period_initial = 0;               // s; 0: from the model's guess loop period
  std::string phase_fix;                   // state fixed at 0 at t = 0 ("" none)
  bool induction = false;
  int wake_elements = 24;     // M per wing per period T
  int duplicates = 3;         // N_d
  int window_intervals = 8;   // N_w
  int window_neighbours = 4;  // N_f
  // The window centred on each node's own time with a blended edge `window_edge`
  // element spacings T / M wide (ocp/window_of_influence.hpp), instead of
  // Eq. 56-57's window that updates from one window interval to the next.
  bool continuous_window = false;
  double window_edge = 1.0;
  // A bound on each component of the induced velocity at the wings, m/s
  // (infinite: none). Element wakes hold only away from the vortex cores;
  // with loops that differ, a wing can place itself in the core of the wake
  // an earlier loop shed, and the strengths, which grow with the airspeed
  // the wake induces, feed back round the period (docs/validation.md).
  double induced_speed_max = std::numeric_limits<double>::infinity();
  bool induction_in_shedding = false;  // apparent wind for shedding with or without induction
  // Variable bounds of x and z at every collocation node (default) or only at
  // each interval's end, which is the next interval's start (paper B's code
  // holds them at its shooting nodes); path constraints are at the interval
  // ends either way. The phase fix stays.
  bool bounds_at_interval_ends = false;
  // The model's path constraints at every collocation node instead of at
  // each interval's end only (limits that must hold all along, e.g. a
  // pumping cycle's tether force and airspeed).
  bool path_constraints_at_nodes = false;
  // N_d counts the copies after the first one the wake does not ignore, so
  // every element in the window has N_d + 1 copies (paper B's code: one loop
  // and three dipoles for every ring); default: copies m0 .. m0 + N_d, of
  // which the own near wake's are skipped.
  bool duplicates_after_near_wake = false;
  // The element wake's carried settings (ElementWakeModel::carried_settings)
  // as NLP parameters named "wake.NAME", which `optimize.sensitivities` can
  // differentiate by; off, the wake uses its own values (the same numbers).
  bool carry_wake_settings = false;
  // Design parameters held at given values (theta index, SI value): a design
  // study's fixed choices (a tether already bought), or a point to compare
  // against (optimize.hold).
  std::vector<std::pair<int, double>> held_parameters;
};

// The settings' own consistency, which needs no model: each problem with the
// setting it is about. The optimize spec's rules report them at the key's
// place in the file (so `kitewake check` finds them); PeriodicOcp refuses
// them too, for callers that build settings in code.
struct OcpSettingsProblem {
  std::string key;      // e.g. "window_neighbours"
  std::string message;  // e.g. "N_f = 8: the window 2 N_f + 1 = 17 is wider than ..."
};
KITEWAKE_API std::vector<OcpSettingsProblem> settings_problems(const OcpSettings& s);

// Homotopy weights, shared by the blocks (one NLP structure for every step).
struct OcpWeights {
  double power = 1;           // on the objective of Eq. 35
  double tracking = 0;        // on tracking the initial guess
  double fictitious = 0;      // on the squared (scaled) homotopy controls
  double regularization = 1e-6;  // on the squared (scaled) other controls
  double induction = 1;       // factor on the wake's induced velocity
  double design = 0;          // on the squared (scaled) deviation of theta from its guess
};

// The lifted state of one wake element (paper B Eq. 20, 22, 31-33): its
// position at shedding (3), its strength Gamma |u_a| dtau (the midpoint weight
// ds = |u_a| dtau of Eq. 51 rides on it: the element velocity is linear in
// Gamma), its normal (3) and chord (3), and the convection displacement over
// one period T u_conv (3). An element of age a periods sits at position +
// a displacement. The names are the NLP variables' and the Python module's.
inline constexpr int kElementSize = 13;
inline constexpr std::array<const char*, kElementSize> kElementColumns{
    "p.x", "p.y", "p.z", "strength", "n.x", "n.y", "n.z", "c.x", "c.y", "c.z", "D.x", "D.y", "D.z"};

struct OcpTrajectory {
  double period = 0;
  std::vector<double> theta;
  std::vector<double> time;  // every collocation node (t = 0 is not one)
  std::vector<std::vector<double>> x, u, z, w, outputs;
  std::vector<double> x0;  // the state at t = 0
  // The piecewise-constant controls: u of interval k on [k, k + 1) T / N.
  std::vector<std::vector<double>> interval_controls;
  // An element wake's lifted elements (empty otherwise), [wing][shedding
  // point][kElementColumns]; their shedding times in s and each wing's
  // element width in m.
  std::vector<std::vector<std::vector<double>>> elements;
  std::vector<double> shed_time;
  std::vector<double> element_width;
};

// The induced velocity the element-wake transcription assigns to each wing,
// at the collocation nodes (at_node) and between them (PeriodicOcp::
// induced_velocity_profile).
// Where a wing comes closest to an element it counts, against the wake length
// the element stands for (the distance between its neighbours' centres). The
// sum over point elements (Eq. 51) stands for the continuous wake only at
// distances of about that length and more, the overlap condition of vortex
// particle methods; closer, one element's near field dominates, and the
// optimizer can exploit it.
struct ElementApproach {
  double distance_m = 0;  // from the wing to the element copy's centre or either trailing filament
  double spacing_m = 0;   // between the centres of the element and its neighbour
  double time_s = 0;      // the node's time in the period
  int wing = -1;          // none: no element counted
  double ratio() const { return spacing_m > 0 ? distance_m / spacing_m : 0.0; }
};

struct InducedVelocityProfile {
  std::vector<double> time;                 // s, over the period T
  std::vector<bool> at_node;                // a collocation node (its lifted w), or between nodes
  std::vector<std::vector<double>> w;       // [sample][3 per wing], m/s
};

class KITEWAKE_API PeriodicOcp {
 public:
  // `wake` of either face: an element wake (with `convection`) or a steady
  // one (paper T at the loop's operating point; single-wing models only).
  PeriodicOcp(std::shared_ptr<const KiteDynamics> model, std::shared_ptr<const WakeModel> wake,
              std::shared_ptr<const ConvectionLaw> convection, OcpSettings settings);

  BlockNlp& nlp() { return nlp_; }
  const BlockNlp& nlp() const { return nlp_; }
  OcpWeights& weights() { return *weights_; }
  const OcpSettings& settings() const { return s_; }
  const KiteDynamics& model() const { return *model_; }

  // Homotopy controls free (the first steps) or fixed at zero.
  void set_homotopy_controls_free(bool free);
  // T fixed at `value` or free within its bounds.
  void fix_period(bool fixed, double value);
  // Element and induced-velocity variables made consistent with the rest of x (SI).
  void lift_wake(std::vector<double>& x) const;
  // Objective reference: |average output| at x, so the scaled objective is O(1).
  void set_objective_reference(std::span<const double> x);
  double objective_reference() const { return *objective_ref_; }
  void set_objective_reference_value(double v) { *objective_ref_ = v; }

  OcpTrajectory trajectory(std::span<const double> x) const;
  double average_output(std::span<const double> x, int output) const;
  // Its average over each of the K loops of the period, in flying order (an
  // output the role reversal's wing swap leaves alone, as the objective:
  // the second half period repeats the first's values).
  std::vector<double> loop_averages(std::span<const double> x, int output) const;
  // Its derivative along dx (exact: forward mode through the model's outputs).
  double average_output_derivative(std::span<const double> x, std::span<const double> dx, int output) const;
  int output_index(const std::string& name) const;
  int period_index() const { return v_.period; }
  const std::vector<int>& theta_indices() const { return v_.theta; }
  // The variables of the wake's carried settings (with carry_wake_settings;
  // named "wake.NAME") and their units, in the model's order.
  const std::vector<int>& wake_setting_indices() const { return v_.wake_settings; }
  const std::vector<std::string>& wake_setting_units() const { return wake_setting_units_; }
  std::vector<double> initial() const;
  void set_initial(std::span<const double> x);
  // An element wake's induced velocity at `samples_per_interval` evenly
  // spaced times in each interval and at its collocation nodes: the sum the
  // NLP's rows hold at the nodes, taken at any time (empty without one).
  InducedVelocityProfile induced_velocity_profile(std::span<const double> x, int samples_per_interval) const;
  // The closest approach in element spacings over every wing, node and
  // element copy the rows count (wing -1 without an element wake).
  ElementApproach closest_element_approach(std::span<const double> x) const;
  // Largest |w| over the wings and nodes (0 without induction).
  double max_induced_velocity(std::span<const double> x) const;
  // Number of element-velocity blocks (for reports).
  std::size_t wake_blocks() const { return wake_blocks_; }
  // Element copies over those blocks (each one kernel evaluation per wing pass).
  std::size_t wake_copies() const { return wake_copies_; }

 private:
  // The NLP's variables by role. Nodes are [interval k][node j][component c]:
  // j = 0 is the interval's start (the previous interval's end), j = 1..d
  // its collocation points; a control is constant on its interval.
  struct Variables {
    std::vector<std::vector<std::vector<int>>> state;  // [k][0..d][c]; state[k][0] == state[k - 1][d]
    std::vector<std::vector<std::vector<int>>> state_rate, algebraic, induced;  // [k][j - 1][c]
    std::vector<std::vector<int>> control;  // [k][c]
    std::vector<int> theta;
    int period = -1;
    // An element wake: the node arguments interpolated at each shedding
    // point s, the elements shed there ([wing][s][kElementColumns]) and the
    // wake's carried settings (with carry_wake_settings).
    std::vector<std::vector<int>> shed_state, shed_algebraic, shed_induced;
    std::vector<std::vector<std::vector<int>>> element;
    std::vector<int> wake_settings;
  };
  // A lifted variable v and its row  v - f(others) = 0  (lift_wake).
  using Lift = std::vector<std::pair<int, int>>;

  // The pieces of the transcription, in the order they add to the NLP
  // (periodic_ocp.cpp; the wakes in periodic_ocp_wake.cpp and
  // periodic_ocp_steady_wake.cpp).
  void check_periodicity() const;
  void check_wake() const;
  double initial_period() const;
  double loop_duration(double T) const;
  void add_variables(std::vector<int>& idx, const std::vector<VariableInfo>& info, const std::string& prefix,
                     double scale_factor = 1.0);
  void add_node_variables(double T0);
  std::vector<std::vector<std::vector<double>>> set_guess(double T0);  // returns the tracked states [k][j - 1]
  void add_node_rows(const std::vector<std::vector<std::vector<double>>>& tracked);
  void add_interval_and_design_costs();
  void add_periodicity();
  void apply_bound_and_phase_options();
  std::vector<int> node_inputs(int k, int j) const;  // xdot, x, u, z, theta, w at (k, j >= 1)
  std::vector<VariableInfo> induced_velocity_info() const;  // w per wing (x, y, z), m/s
  // An element wake (paper B Sect. 5.2-5.3).
  void build_wake();
  void add_shedding_points();
  void add_wake_settings();
  void add_elements();
  void add_induced_velocity_rows();
  struct SeenElement;  // an element in a node's window, its copies and weight (periodic_ocp_wake.cpp)
  WindowOfInfluence window() const;
  std::vector<SeenElement> elements_seen(int k, double tau, int observer) const;
  // A steady wake (paper T at the loop's operating point).
  void build_steady_wake();

  std::shared_ptr<const KiteDynamics> model_;
  std::shared_ptr<const ElementWakeModel> wake_;
  std::shared_ptr<const SteadyWakeModel> steady_wake_;
  std::shared_ptr<const ConvectionLaw> conv_;
  OcpSettings s_;
  RadauCollocation rc_;
  BlockNlp nlp_;
  std::shared_ptr<OcpWeights> weights_;
  std::shared_ptr<double> objective_ref_;
  int nx_ = 0, nu_ = 0, nz_ = 0, nth_ = 0, nw_ = 0, nwings_ = 0, objective_output_ = 0;
  double loop_period_guess_ = 0;
  Variables v_;
  std::vector<std::string> wake_setting_units_;
  std::vector<double> shed_time_;      // sigma_s in units of T, per shedding point
  std::vector<int> shed_interval_;     // the interval each shedding point lies in
  std::vector<double> element_width_;  // per wing
  // What lift_wake makes consistent, in this order: the interpolated node
  // arguments, the elements, the induced velocities; a steady wake's levels
  // (the loop averages, then what is computed from them, then the inductions).
  Lift lift_interpolation_, lift_elements_, lift_induced_;
  std::vector<Lift> lift_steady_;
  std::size_t wake_blocks_ = 0, wake_copies_ = 0;
};

}  // namespace kitewake
