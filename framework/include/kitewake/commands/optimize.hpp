#pragma once
// `kitewake optimize FILE.yaml --out DIR`: the wake-aware periodic optimal
// control problem of paper B Sect. 5-6 (ocp/periodic_ocp.hpp), solved by the
// scenario's NLP backend through a homotopy (tracking the model's guess orbit
// with fictitious forces, then the objective, then the wake), each step warm
// started from the last.
//
// DIR/summary.json   status, iterations, cpu_s, cpu_per_iter_s, avg_tether_force_N,
//                    avg_airspeed_mps, half_period_s, l_t_m, l_s_m, d_t_m, d_s_m, ...
// DIR/trajectory.csv every collocation node: t, states, controls, algebraics,
//                    induced velocities, outputs
// DIR/solution.json  every NLP variable by name (a warm start: `warm_start: DIR/solution.json`)
// DIR/orbit.csv      the full period in `kitewake simulate`'s trajectory format
// DIR/orbit.png, DIR/induced_velocity.png  (paper B Fig. 10 and 12)
// DIR/orbit_3d.png   the orbit in 3-D with the element wake at the period's end
// A failed step keeps its last iterate in these files and exits with code 1.

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "kitewake/commands/stage.hpp"
#include "kitewake/config/scenario.hpp"
#include "kitewake/ocp/periodic_ocp.hpp"

namespace kitewake {

// The `optimize:` section: the transcription's settings and the homotopy's.
struct OptimizeSettings {
  OcpSettings ocp;
  std::vector<std::string> homotopy{"tracking", "power", "induction"};
  std::vector<double> induction_steps{1.0};
  bool hold_period_for_wake = true;
  double regularization = 1e-6;
  double design_regularization = 0;
  double wake_barrier = 1e-4;
  double fictitious_penalty = 1000;
  // An induction step that does not converge is retried from the last
  // solved step in two halves, up to this many times over; it counts as not
  // converged after induction_step_max_iter iterations while halvings are left.
  int induction_halvings = 3;
  int induction_step_max_iter = 250;
  std::string warm_start;
  bool warm_start_fallback = false;
  // Settings the components carry as parameters (the dynamics' and an
  // element wake's, e.g. "dynamics.wind_speed", "wake.core_radius"): the
  // optimum's sensitivities to them.
  std::vector<std::string> sensitivities;
  // What the optimum determines: the objective's change with T and each free
  // design parameter held off the optimum, and the flattest combinations
  // (flat_directions.json).
  bool flat_directions = false;
  // optimize.hold: {NAME: value}: T or design parameters held (resolved
  // against the model into OcpSettings' period bounds and held_parameters).
  OptionMap hold;
};

// Its spec, each key bound to its field (defaults from OptimizeSettings).
KITEWAKE_API ParameterSpec optimize_spec();
// The wake an optimization with induction can use (either face) and its
// convection law, as rules of the scenario spec.
KITEWAKE_API void optimize_scenario_rules(ParameterSpec& scenario);
KITEWAKE_API OptimizeSettings read_optimize_settings(const Parameters& section);

// What a run computed, for callers in code (the Python module): filled
// whenever the run writes its outputs, solved or not (`status` says which,
// as summary.json does).
struct OptimizeResult {
  std::string status;        // "solved", "infeasible", "iteration_limit", "failed", ...
  std::string summary_json;  // summary.json's text
  OcpTrajectory trajectory;  // every collocation node of the final iterate
  std::vector<std::string> state_names, control_names, algebraic_names, parameter_names, output_names;
  std::vector<std::string> variable_names;  // solution.json's: every NLP variable
  std::vector<double> solution;             // SI, in that order
  std::string solution_json;                // solution.json's text, with the multipliers (a warm start)
  std::string flat_directions_json;         // flat_directions.json's text (optimize.flat_directions), else empty
};

// What a caller in code hands a run: where to put what it computed (also
// when the run then throws a RunError for a failed solve), and an observer
// called at every solver iteration of every homotopy step with the step's
// name; returning false stops the solve, which then ends as a failed step
// (status "stopped", its last iterate written and returned).
// A solution of the optimize NLP, what solution.json holds: every variable
// by name with its SI value, the objective reference its multipliers belong
// to, and the multipliers in SI (empty when not known): of each row by name,
// and of each variable's bounds in the order of `names`.
struct OcpSolution {
  std::vector<std::string> names;
  std::vector<double> values;
  std::optional<double> objective_reference;
  std::vector<std::string> constraint_names;
  std::vector<double> lambda, z_lower, z_upper;
  // What the solution was a solution of, to tell a restart of the same
  // problem from a neighbour's start: a digest of the NLP's names and bounds,
  // and its rows' values at the solution (SI, in constraint_names' order).
  std::string problem_digest;
  std::vector<double> constraint_values;
};
// solution.json's text as an OcpSolution; an InputError naming `origin`
// (optimize.warm_start's file, say) for text that is not one.
KITEWAKE_API OcpSolution parse_ocp_solution(const std::string& text, const std::string& origin);

struct OptimizeHooks {
  OptimizeResult* result = nullptr;
  std::function<bool(const std::string& step, const IterationInfo& info)> on_iteration;
  // A solution to start from instead of optimize.warm_start's file (the same
  // rules: by variable name, multipliers when whole).
  std::optional<OcpSolution> warm_start_solution;
};

// Stage::check returns once the settings are read, the components created,
// both NLPs built and the warm-start file (if any) matched to them.
KITEWAKE_API void run_optimize(const Scenario& scenario, const std::filesystem::path& out_dir,
                               Stage stage = Stage::run, const OptimizeHooks& hooks = {});

}  // namespace kitewake
