#include "kitewake/commands/optimize.hpp"

#include <fmt/format.h>

#include <chrono>
#include <optional>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <omp.h>

#include "kitewake/core/atomic_file.hpp"
#include "kitewake/core/error.hpp"
#include "kitewake/io/csv.hpp"
#include "kitewake/io/plot.hpp"
#include "kitewake/ocp/periodic_ocp.hpp"
#include "kitewake/params/bound_spec.hpp"
#include "replay.hpp"
#include "homotopy_schedule.hpp"
#include "outputs.hpp"
#include "flat_directions.hpp"
#include "sensitivities.hpp"
#include "warm_start.hpp"
#include "../scenario_components.hpp"
#include "../run_summary.hpp"

namespace fs = std::filesystem;

namespace kitewake {

namespace {
// Each setting of `optimize:` declared once, bound to the field it fills
// (params/bound_spec.hpp); the defaults are those of OptimizeSettings and
// OcpSettings. Static: its rules refer to it for the whole run.
const BoundSpec<OptimizeSettings>& binding() {
  static const BoundSpec<OptimizeSettings> b = [] {
    using S = OptimizeSettings;
    auto ocp = [](auto member) { return [member](S& s) -> auto& { return s.ocp.*member; }; };
    BoundSpec<S> b("Periodic optimal control with or without the wake (paper B Sect. 5-6).");
    b.integer("intervals", ocp(&OcpSettings::intervals), "Collocation intervals N over the period T.").at_least(1).at_most(200);
    b.integer("degree", ocp(&OcpSettings::degree), "Radau IIA collocation degree d.").at_least(1).at_most(9);
    b.choice("periodicity", ocp(&OcpSettings::role_reversal), "role_reversal", "periodic",
             "role_reversal: optimize half a loop and match each wing's end state to the other's start "
             "(paper B Eq. 60; needs a model with a symmetry map); periodic: x(T) = x(0).");
    b.integer("loops_per_period", ocp(&OcpSettings::loops_per_period),
              "K: loops per period (paper B Sect. 7's multi-loop orbit), each free in shape, each T / K long "
              "(with role reversal: K odd, T is half of K loops). intervals, wake_elements and window_intervals "
              "count over the period, and so do the wake's ages and duplicates: to resolve each loop as one loop "
              "is at K = 1, multiply them by K; the window compares loop positions, so a wing sees the earlier "
              "loops' elements where it flies. The guess winds K times.")
        .at_least(1)
        .at_most(12);
    b.string("objective_output", ocp(&OcpSettings::objective_output),
             "The model output whose average is maximized (Eq. 35).");
    b.real("period_min", ocp(&OcpSettings::period_min), "s",
           "Lower bound on T (the half period with role reversal; Table 2).")
        .above(0);
    b.real("period_max", ocp(&OcpSettings::period_max), "s", "Upper bound on T.").above(0);
    b.real("period_initial", ocp(&OcpSettings::period_initial), "s",
           "Initial T; 0 takes it from the model's guess orbit.")
        .at_least(0);
    b.real("induced_speed_max", ocp(&OcpSettings::induced_speed_max), "m/s",
           "A bound on each component of the induced velocity at the wings (.inf: none). The element wake holds "
           "away from the vortex cores; with several loops per period a wing can fly into the core of the wake "
           "an earlier loop shed, where the wake's strength, which grows with the airspeed it induces, runs away "
           "round the period (summary.json's max_induced_speed_mps says how close a run came, and its "
           "closest_element how near a wing passed an element against the wake length it stands for).")
        .above(0);
    b.string("phase_fix", ocp(&OcpSettings::phase_fix), "A state fixed at 0 at t = 0 to remove the time shift (e.g. dq0.y).");
    b.boolean("induction", ocp(&OcpSettings::induction),
              "Include the wake (the `wake:` and `convection:` components); false is the no-induction (NI) case.");
    b.integer("wake_elements", ocp(&OcpSettings::wake_elements),
              "M: wake elements per wing per period T, shed at evenly spaced times.")
        .at_least(1);
    b.integer("duplicates", ocp(&OcpSettings::duplicates),
              "N_d: copies of each element convected one more period each (Eq. 48).")
        .at_least(0);
    b.integer("window_intervals", ocp(&OcpSettings::window_intervals),
              "N_w: intervals of the window grid per period T (divides intervals).")
        .at_least(1);
    b.integer("window_neighbours", ocp(&OcpSettings::window_neighbours),
              "N_f: neighbouring window intervals on each side in the window (Eq. 54-55).")
        .at_least(0);
    b.choice("window", ocp(&OcpSettings::continuous_window), "continuous", "discrete",
             "discrete: each node sees the elements shed within N_f window intervals of its own (Eq. 56-57), a "
             "window that jumps from one interval to the next; continuous: a window centred on the node's own "
             "time, 2 N_f + 1 window intervals wide on average, whose elements enter and leave it smoothly over "
             "window_edge (paper B's remedy for the oscillating induced velocity of few elements, Sect. 6.2).");
    b.real("window_edge", ocp(&OcpSettings::window_edge), "1",
           "The continuous window's blended edge e, in element spacings T / M: weight 1 up to N_f + 1/2 window "
           "intervals less e/2 from the node, 0 from N_f + 1/2 plus e/2, a quintic smooth step between. One "
           "spacing: as an element fades in at one edge the one at the other fades out, and a node sees one "
           "element more than the discrete window's.")
        .above(0)
        .only_when("window", {"continuous"});
    b.boolean("induction_in_shedding", ocp(&OcpSettings::induction_in_shedding),
              "Shed elements with the apparent wind including the induced velocity (default: kinematic, as AWEbox).");
    b.choice("bounds_at", ocp(&OcpSettings::bounds_at_interval_ends), "interval_ends", "collocation_nodes",
             "Where the bounds of the states and algebraic variables hold: at every collocation node, or only at "
             "each interval's end (the next one's start), as paper B's code holds them at its shooting nodes. "
             "Path constraints: path_constraints_at. With induction, the steps before the wake "
             "keep the bounds at every node (the homotopy's start needs them).");
    b.choice("path_constraints_at", ocp(&OcpSettings::path_constraints_at_nodes), "collocation_nodes",
             "interval_ends",
             "Where the model's path constraints (Eq. 36) hold: at each interval's end (paper B's code: its shooting "
             "nodes), or at every collocation node (limits that must hold all along, e.g. a pumping cycle's tether "
             "force and airspeed).");
    b.boolean("duplicates_after_near_wake", ocp(&OcpSettings::duplicates_after_near_wake),
              "Count N_d from the first copy of an element that the wake does not ignore, so every element in the "
              "window has N_d + 1 copies (paper B's code: a loop and three dipoles per ring); false: copies 0..N_d "
              "from shedding, the own near wake's skipped.");
    b.string_vector("homotopy", &S::homotopy,
                    "Steps, each warm-started from the last: tracking (follow the model's guess orbit, fictitious "
                    "forces free), power (the objective on, fictitious forces penalized, then removed), induction "
                    "(the wake factor raised through induction_steps).");
    b.real_vector("induction_steps", &S::induction_steps, "1", "The wake factors of the induction step, ending at 1.");
    b.boolean("hold_period_for_wake", &S::hold_period_for_wake,
              "With induction: keep T at its initial value through the power and induction steps and free it "
              "in a last step. At the no-induction optimum T sits at its lower bound, where the wake is "
              "strongest; adding the wake there is a large jump, at the guess's long period a small one.");
    b.real("regularization", &S::regularization, "1", "Weight on the squared scaled controls (smooths the controls).")
        .at_least(0);
    b.real("design_regularization", &S::design_regularization, "1",
           "Weight on the squared scaled deviation of the design parameters theta from their guess (AWEbox's "
           "theta_regularisation, 1e-9 in paper B's code): decides the parameters the objective leaves free, e.g. "
           "the main tether's diameter above its stress bound.")
        .at_least(0);
    b.real("wake_barrier", &S::wake_barrier, "1",
           "The barrier parameter a warm-started wake step starts from (Ipopt's mu_init there); such a step also "
           "starts 1e-9 from the bounds, which is what keeps it near the carried-over point. Under the adaptive "
           "barrier update (ipopt's default) Ipopt then sets mu from the complementarity itself: mu_init from 1e-4 "
           "to 10 changed no iteration of a warm start (docs/performance.md); with `mu_strategy: monotone` it is "
           "the barrier the step starts from.")
        .above(0);
    b.real("fictitious_penalty", &S::fictitious_penalty, "1",
           "Weight on the squared scaled fictitious forces in the power step.")
        .at_least(0);
    b.integer("induction_halvings", &S::induction_halvings,
              "An induction step that does not converge (e.g. the power curve's 8 m/s case from the circular "
              "guess, 0.6 -> 1) is retried from the last solved step with the wake factor raised halfway first, "
              "each half again up to this many times over. 0: a step that does not converge ends the run.")
        .at_least(0)
        .at_most(8);
    b.integer("induction_step_max_iter", &S::induction_step_max_iter,
              "Iterations after which an induction step with halvings left counts as not converged and is "
              "halved (the solver's own limit for the last try). Paper B's cases take 3-65 per step, the 8 m/s "
              "power-curve case 150-170 in its halved steps.")
        .at_least(1);
    b.string("warm_start", &S::warm_start,
             "A solution.json to start from (skips the homotopy); relative to this file. Its own problem's solution "
             "restarts at 1e-9 from the bounds (1-2 iterations); a neighbour's (another setting) starts at Ipopt's own "
             "distance from them.")
        .relative_to_file();
    b.boolean("warm_start_fallback", &S::warm_start_fallback,
              "If the warm start does not cover every variable with its multipliers (a different discretization), "
              "or its solve fails, run the homotopy instead (what `kitewake sweep` asks for when it starts a case "
              "from its neighbour).");
    b.string_vector("sensitivities", &S::sensitivities,
                    "Settings to differentiate the optimum by (e.g. [dynamics.wind_speed, dynamics.wing_mass, "
                    "wake.core_radius]: those the dynamics and the element wake carry as parameters, see their "
                    "pages): "
                    "sensitivities.json and .csv, from the KKT system at the solution (SuiteSparse UMFPACK).");
    b.options("hold", &S::hold,
              "T or design parameters held at given values, by name, e.g. {T: 4.4, l_s: 439.3}: a design "
              "study's fixed choices, or another optimum's point to compare against (T held is period_min = "
              "period_max = the value).");
    b.boolean("flat_directions", &S::flat_directions,
              "Report what the optimum determines (flat_directions.json): the objective's change, to second order, "
              "when the problem is re-solved with T or a design parameter held 5 % off its optimum (the others "
              "re-optimized), and the combinations held together along which it changes least; from the KKT "
              "system at the solution (SuiteSparse UMFPACK).");
    // Rules across settings, each placed at its own key.
    for (const char* key : {"intervals", "degree", "loops_per_period", "period_max", "period_initial", "wake_elements",
                            "window_intervals", "window_neighbours", "window_edge", "duplicates"})
      b.rule({key}, [key = std::string(key)](const S& s) -> std::optional<std::string> {
        for (const auto& problem : settings_problems(s.ocp))
          if (problem.key == key) return problem.message;
        return std::nullopt;
      });
    b.rule({"homotopy"}, [](const S& s) -> std::optional<std::string> {
      for (const auto& h : s.homotopy)
        if (h != "tracking" && h != "power" && h != "induction")
          return "unknown step '" + h + "' (steps: tracking, power, induction)";
      return std::nullopt;
    });
    b.rule({"induction_steps"}, [](const S& s) -> std::optional<std::string> {
      if (s.induction_steps.empty() || s.induction_steps.back() != 1.0) return "must end at 1";
      return std::nullopt;
    });
    return b;
  }();
  return b;
}
}  // namespace

ParameterSpec optimize_spec() { return binding().spec(); }

void optimize_scenario_rules(ParameterSpec& scenario) {
  add_wake_rules(scenario, "optimize", [](const Parameters& root) -> std::optional<WakeNeeds> {
    const auto& section = root.get_component("optimize");
    if (!section.parameters || !binding().read(*section.parameters).ocp.induction) return std::nullopt;
    return WakeNeeds{{WakeFace::element, WakeFace::steady}, "optimize"};
  });
}

OptimizeSettings read_optimize_settings(const Parameters& section) { return binding().read(section); }

namespace {
// The transcription names a bad setting as "optimize.KEY: ..."; the key's
// place in the file goes in front (the section's, for a default).
std::string located(const Scenario& sc, const ComponentConfig& section, const std::string& what) {
  const std::string prefix = "optimize.";
  if (what.rfind(prefix, 0) != 0) return sc.file.string() + ": " + what;
  std::size_t end = prefix.size();
  while (end < what.size() && (std::islower(static_cast<unsigned char>(what[end])) || what[end] == '_')) ++end;
  const std::string key = what.substr(prefix.size(), end - prefix.size());
  const Parameters& p = *section.parameters;
  const SourceLocation& at = p.contains(key) && p.given(key) ? p.location(key) : section.location;
  return (at.file.empty() ? sc.file.string() : at.to_string()) + ": " + what;
}
}  // namespace

namespace {

// Plan: the components and the NLPs of a run. The steps without wake run on
// the (much smaller) no-induction NLP; its solution carries over to the wake
// NLP by variable name.
struct OptimizeProblem {
  OptimizeSettings settings;
  std::shared_ptr<const KiteDynamics> model;
  std::shared_ptr<NlpBackend> solver;
  std::unique_ptr<PeriodicOcp> ni, full;  // full: with the wake (null without induction)
  std::vector<SensitivitySetting> sensitivities;  // optimize.sensitivities, resolved
  PeriodicOcp& final_ocp() const { return full ? *full : *ni; }
};

// optimize.hold against the model: T into the period bounds, the design
// parameters (not the components' carried settings) into held_parameters.
void resolve_held(const Scenario& sc, const ComponentConfig& section, const KiteDynamics& model, OptimizeSettings& st) {
  const auto& P = model.layout().parameters;
  for (const auto& [name, value] : st.hold) {
    const std::optional<double> number = option_number(value);
    if (!number) throw InputError(located(sc, section, "optimize.hold." + name + ": expected a number"));
    const double v = *number;
    if (name == "T") {
      if (!(v > 0)) throw InputError(located(sc, section, fmt::format("optimize.hold.T: {} s is not a positive period", v)));
      st.ocp.period_min = st.ocp.period_max = st.ocp.period_initial = v;
      continue;
    }
    std::string names;
    int found = -1;
    for (std::size_t k = 0; k < P.size(); ++k) {
      if (!P[k].setting.empty()) continue;
      names += (names.empty() ? "" : ", ") + P[k].name;
      if (P[k].name == name) found = static_cast<int>(k);
    }
    if (found < 0)
      throw InputError(located(sc, section, fmt::format("optimize.hold: '{}' is not a design parameter of the model "
                                                        "(its design parameters: {}; T holds the period)",
                                                        name, names)));
    st.ocp.held_parameters.push_back({found, v});
  }
}

OptimizeProblem plan_problem(const Scenario& sc, const ComponentConfig& section, Stage stage) {
  OptimizeProblem pr;
  if (!sc.has("dynamics")) throw InputError(located(sc, section, "optimize needs a `dynamics:` component"));
  if (!sc.has("solver")) throw InputError(located(sc, section, "optimize needs a `solver:` component (ipopt or nlopt)"));
  pr.model = sc.registry->create_as<KiteDynamics>(sc.root.get_component("dynamics"), ComponentKind::dynamics,
                                                  "kite dynamics");
  pr.solver = sc.registry->create_as<NlpBackend>(sc.root.get_component("solver"), ComponentKind::solver, "NLP backend");
  pr.settings = read_optimize_settings(*section.parameters);
  resolve_held(sc, section, *pr.model, pr.settings);
  const OcpSettings& s = pr.settings.ocp;
  std::shared_ptr<const WakeModel> wake;
  std::shared_ptr<const ConvectionLaw> conv;
  if (s.induction) {
    if (!sc.has("wake")) throw InputError(located(sc, section, "optimize.induction: true needs a `wake:` component"));
    // Either face serves: an element wake with its convection law, or a
    // steady one at the loop's operating point (which transports its own wake).
    wake = create_wake(sc, {WakeFace::element, WakeFace::steady}, "optimize");
    conv = create_convection(sc, *wake);
  }
  try {
    auto spec_of = [&](const char* slot) -> const ParameterSpec* {
      if (!sc.has(slot)) return nullptr;
      const PluginRecord* rec = sc.registry->find(sc.root.get_component(slot).type);
      return rec ? &rec->descriptor.spec : nullptr;
    };
    pr.sensitivities = plan_sensitivities(*pr.model, wake.get(), pr.settings.sensitivities, spec_of("dynamics"),
                                          spec_of("wake"));
  } catch (const InputError& e) {
    throw InputError(located(sc, section, e.what()));
  }
  auto build = [&](bool induction) {
    OcpSettings si = s;
    si.induction = induction;
    // The wake's settings become NLP parameters only when asked for.
    si.carry_wake_settings = induction && needs_wake_settings(pr.sensitivities);
    // Bounds at the interval ends only on the final NLP: the steps before the
    // wake keep them at every node (relaxed from the start, the reference's
    // power step at the held period fell to 19 kN and was infeasible).
    si.bounds_at_interval_ends = s.bounds_at_interval_ends && induction == s.induction;
    const auto b0 = std::chrono::steady_clock::now();
    std::unique_ptr<PeriodicOcp> o;
    try {
      o = std::make_unique<PeriodicOcp>(pr.model, induction ? wake : nullptr, induction ? conv : nullptr, si);
    } catch (const InputError& e) {
      throw InputError(located(sc, section, e.what()));
    }
    const double bs = std::chrono::duration<double>(std::chrono::steady_clock::now() - b0).count();
    if (stage == Stage::run)
      fmt::print("NLP ({}): {} variables, {} constraints, {} Jacobian and {} Hessian nonzeros, {} wake blocks ({:.2f} s)\n",
                 induction ? "with wake" : "no induction", o->nlp().num_variables(), o->nlp().num_constraints(),
                 o->nlp().jacobian_pattern().nnz(), o->nlp().hessian_pattern().nnz(), o->wake_blocks(), bs);
    return o;
  };
  pr.ni = build(false);
  if (s.induction) pr.full = build(true);
  return pr;
}

// Run: the iterate and the solver's multipliers carried from step to step.
class HomotopyRun {
 public:
  HomotopyRun(const Scenario& sc, OptimizeProblem& pr, fs::path out, const OptimizeHooks& hooks)
      : sc_(sc), pr_(pr), out_(std::move(out)), hooks_(hooks), plots_(out_), x_(pr.ni->initial()) {
    for (const auto& u : pr.model->layout().controls) has_fictitious_ = has_fictitious_ || u.homotopy;
  }

  // The warm start of optimize.warm_start; false if it was not used (with
  // the fallback: the file does not fit, or its solve failed).
  bool warm_start(const WarmStartSource& source);
  // The homotopy (homotopy_schedule.hpp): each step's changes, in order, then its solve.
  void run_schedule();
  void report() const {
    write(pr_.final_ocp(), x_, "solved");
    if (!pr_.sensitivities.empty())
      write_sensitivities(out_, pr_.final_ocp(), x_, steps_.back().result, pr_.sensitivities);
    if (pr_.settings.flat_directions) {
      std::string text = write_flat_directions(out_, pr_.final_ocp(), x_, steps_.back().result);
      if (hooks_.result) hooks_.result->flat_directions_json = std::move(text);
    }
    if (!write_replay(out_, sc_, pr_.final_ocp(), pr_.final_ocp().trajectory(x_), pr_.settings.ocp.induction))
      fmt::print("no replay.yaml: role reversal on a model without a control symmetry\n");
  }
  // With optimize.hold_period_for_wake, T is held in the wake steps.
  void hold_period_if_asked() {
    if (pr_.full && pr_.settings.ocp.induction && pr_.settings.hold_period_for_wake)
      pr_.full->fix_period(true, pr_.full->nlp().variables()[pr_.full->period_index()].initial);
  }

 private:
  OcpWeights weights(double power, double tracking, double fictitious, double induction) const {
    return OcpWeights{power, tracking, fictitious, pr_.settings.regularization, induction,
                      pr_.settings.design_regularization};
  }
  // The dynamics' air density, where the model has the setting.
  std::optional<double> air_density() const {
    const auto& p = sc_.root.get_component("dynamics").parameters;
    if (p && p->contains("air_density")) return p->get_real("air_density");
    return std::nullopt;
  }
  double elapsed() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count(); }
  // The outputs of an iterate (solved or the last of a failed step), and the
  // caller's result from the same iterate.
  void write(const PeriodicOcp& ocp, const std::vector<double>& x, const std::string& status) const {
    WrittenOutputs written = write_outputs(out_, ocp, x, steps_, elapsed(), status, warm_report_, air_density(), &plots_);
    if (!hooks_.result) return;
    const DaeLayout& L = ocp.model().layout();
    auto names = [](const std::vector<VariableInfo>& v) {
      std::vector<std::string> n;
      for (const auto& i : v) n.push_back(i.name);
      return n;
    };
    OptimizeResult& r = *hooks_.result;
    r.status = status;
    r.summary_json = std::move(written.summary_json);
    r.trajectory = std::move(written.trajectory);
    r.state_names = names(L.states), r.control_names = names(L.controls), r.algebraic_names = names(L.algebraics);
    r.parameter_names = names(L.parameters), r.output_names = L.outputs;
    r.variable_names.clear();
    for (const auto& v : ocp.nlp().variables()) r.variable_names.push_back(v.name);
    r.solution = x;
    r.solution_json = std::move(written.solution_json);
  }
  // One solve. Not converged: with an iteration cap (> 0), the attempt is
  // reported (stopped at the cap if it got there) and false returned; without
  // one, the last iterate is written and a RunError thrown. A stop asked for
  // by the caller's observer always ends the run.
  bool solve(PeriodicOcp& ocp, const std::string& name, int iteration_cap = 0);
  // The wake factor from `from` (the solved iterate in x_) to `to`, halving
  // the step when it does not converge (optimize.induction_halvings).
  void raise_induction(PeriodicOcp& ocp, double from, double to, const std::string& name, int halvings);
  void enter_wake_nlp();
  void rescale_rows(PeriodicOcp& ocp);
  void run_steps();

  const Scenario& sc_;
  OptimizeProblem& pr_;
  fs::path out_;
  const OptimizeHooks& hooks_;
  mutable PlotProcess plots_;  // started now, draws the figures at the end
  std::chrono::steady_clock::time_point t0_ = std::chrono::steady_clock::now();
  std::vector<double> x_;
  std::vector<StepReport> steps_;
  std::optional<RunWarmStart> warm_report_;  // summary.json's warm_start
  NlpWarmStart warm_;
  bool have_warm_ = false, has_fictitious_ = false, failed_solve_written_ = false;
  const PeriodicOcp* last_solved_ = nullptr;  // the NLP of the last converged step, and its solution
  std::vector<double> last_x_;
};

bool HomotopyRun::solve(PeriodicOcp& ocp, const std::string& name, int iteration_cap) {
  ocp.set_initial(x_);
  fmt::print("---- homotopy step: {} ----\n", name);
  ocp.nlp().reset_timing();
  bool caller_stopped = false, capped = false;
  ocp.nlp().iteration_callback = [&](const IterationInfo& info) {
    if (hooks_.on_iteration && !hooks_.on_iteration(name, info)) return !(caller_stopped = true);
    if (iteration_cap > 0 && info.iteration >= iteration_cap) return !(capped = true);
    return true;
  };
  const auto w0 = std::chrono::steady_clock::now();
  NlpResult r = pr_.solver->solve(ocp.nlp(), have_warm_ ? &warm_ : nullptr);
  ocp.nlp().iteration_callback = nullptr;
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
  if (capped && !converged(r.status)) {
    r.status = NlpStatus::iteration_limit;
    r.solver_status = fmt::format("stopped at optimize.induction_step_max_iter ({})", iteration_cap);
  }
  const bool may_fail = iteration_cap > 0 && !caller_stopped;
  if (!converged(r.status) && may_fail) {
    fmt::print("step {}: {} ({}), {} iterations, {:.2f} s wall: retried in halves\n", name, to_string(r.status),
               r.solver_status, r.iterations, wall);
    steps_.push_back({name, r, wall, &ocp == &pr_.final_ocp(), ocp.nlp().timing()});
    return false;
  }
  if (!r.x.empty()) x_ = ocp.nlp().to_si(r.x);
  warm_.lambda = r.lambda, warm_.z_lower = r.z_lower, warm_.z_upper = r.z_upper;
  warm_.barrier = &ocp == pr_.full.get() ? pr_.settings.wake_barrier : 0.0;
  have_warm_ = !r.lambda.empty();
  fmt::print("step {}: {} ({}), {} iterations, {:.2f} s CPU, {:.2f} s wall\n", name, to_string(r.status),
             r.solver_status, r.iterations, r.cpu_seconds, wall);
  steps_.push_back({name, r, wall, &ocp == &pr_.final_ocp(), ocp.nlp().timing()});
  const auto& t = steps_.back().timing;
  fmt::print("  wall: Hessian {:.2f} s ({} evaluations), Jacobian {:.2f} s, constraints and objective {:.2f} s, "
             "linear solver {}, other {:.2f} s\n",
             t.hessian.seconds, t.hessian.calls, t.jacobian.seconds,
             t.constraints.seconds + t.objective.seconds + t.gradient.seconds,
             r.linear_solver_seconds >= 0 ? fmt::format("{:.2f} s", r.linear_solver_seconds) : std::string("?"),
             std::max(0.0, wall - t.total() - std::max(0.0, r.linear_solver_seconds)));
  std::fflush(stdout);
  if (!converged(r.status)) {
    write(ocp, x_, to_string(r.status));
    failed_solve_written_ = true;
    throw RunError(fmt::format("optimize: homotopy step '{}' did not converge ({}: {}){}; the last iterate is in {}",
                               name, to_string(r.status), r.solver_status,
                               ocp.nlp().last_error.empty() ? "" : " - " + ocp.nlp().last_error, out_.string()));
  }
  last_solved_ = &ocp;
  last_x_ = x_;
  return true;
}

void HomotopyRun::raise_induction(PeriodicOcp& ocp, double from, double to, const std::string& name, int halvings) {
  const std::vector<double> x0 = x_;
  const NlpWarmStart warm0 = warm_;
  const bool have_warm0 = have_warm_;
  ocp.weights().induction = to;
  ocp.lift_wake(x_);
  fmt::print("induction factor {:g}: largest induced velocity at a wing {:.3g} m/s\n", to, ocp.max_induced_velocity(x_));
  if (solve(ocp, name, halvings > 0 ? pr_.settings.induction_step_max_iter : 0)) return;
  // Back to the solved iterate, then the two halves (homotopy step-size control).
  x_ = x0, warm_ = warm0, have_warm_ = have_warm0;
  const double mid = 0.5 * (from + to);
  raise_induction(ocp, from, mid, fmt::format("induction {:g}", mid), halvings - 1);
  raise_induction(ocp, mid, to, name, halvings - 1);
}

// Rows rescaled at the iterate (BlockNlp::autoscale_rows); the carried
// multipliers follow (lambda_scaled = lambda_SI * scale).
void HomotopyRun::rescale_rows(PeriodicOcp& ocp) {
  std::vector<double> before;
  for (const auto& c : ocp.nlp().constraints_info()) before.push_back(c.scale);
  ocp.nlp().autoscale_rows(x_);
  const auto& C = ocp.nlp().constraints_info();
  if (have_warm_ && warm_.lambda.size() == C.size())
    for (std::size_t r = 0; r < C.size(); ++r) warm_.lambda[r] *= C[r].scale / before[r];
}

// Onto the wake NLP by name: variables, bound multipliers, row scales and
// constraint multipliers of the rows both have; the wake's own rows are
// scaled at the carried-over point and start with zero multipliers.
void HomotopyRun::enter_wake_nlp() {
  PeriodicOcp& ni = *pr_.ni;
  PeriodicOcp& full = *pr_.full;
  std::vector<double> xf, zl, zu;
  const auto vn = names_of(ni.nlp());
  by_name(vn, x_, full.nlp(), xf);
  x_ = std::move(xf);
  full.set_initial(x_);
  // The wake rows are velocities (m/s), the dynamics rows forces (up to
  // 1e7 N): every row is scaled to a largest Jacobian entry of 1 here, or
  // the solver chases force residuals at round-off. Multipliers follow:
  // lambda_scaled = lambda_SI * scale.
  full.nlp().autoscale_rows(x_);
  std::unordered_map<std::string, int> row;
  const auto& nc = ni.nlp().constraints_info();
  for (std::size_t r = 0; r < nc.size(); ++r) row[nc[r].name] = static_cast<int>(r);
  auto& fc = full.nlp().constraints_info();
  std::vector<double> lam(fc.size(), 0.0);
  for (std::size_t r = 0; r < fc.size(); ++r)
    if (auto it = row.find(fc[r].name); it != row.end() && have_warm_)
      lam[r] = warm_.lambda[it->second] * fc[r].scale / nc[it->second].scale;
  if (!have_warm_) return;
  std::vector<double> zl0 = warm_.z_lower, zu0 = warm_.z_upper;
  by_name(vn, zl0, full.nlp(), zl);
  by_name(vn, zu0, full.nlp(), zu);
  const auto& fv = full.nlp().variables();
  for (std::size_t i = 0; i < fv.size(); ++i)
    if (std::find(vn.begin(), vn.end(), fv[i].name) == vn.end()) zl[i] = zu[i] = 0.0;
  warm_.lambda = lam, warm_.z_lower = zl, warm_.z_upper = zu;
  warm_.barrier = pr_.settings.wake_barrier;
}

bool HomotopyRun::warm_start(const WarmStartSource& source) {
  const bool fallback = pr_.settings.warm_start_fallback;
  const std::string& wf = source.origin;
  warm_report_ = RunWarmStart{wf, std::nullopt, ""};
  PeriodicOcp& o = pr_.final_ocp();
  // The final problem (its bounds are what tells a restart from a neighbour).
  o.set_homotopy_controls_free(false);
  o.fix_period(false, 0);
  o.weights() = weights(1, 0, 0, 1);
  if (pr_.full) o.nlp().autoscale_rows(read_warm_start(source, o.nlp()).x);  // the wake rows, as in the homotopy
  auto w = read_warm_start(source, o.nlp());
  if (fallback && (w.missing > 0 || !w.has_multipliers)) {
    warm_report_->used = false;
    warm_report_->note = w.missing > 0 ? fmt::format("{} variables of this problem are not in it", w.missing)
                                       : std::string("its rows differ from this problem's (no multipliers for them)");
    fmt::print("warm start from {} not used ({}); running the homotopy\n", wf, warm_report_->note);
    hold_period_if_asked();  // undone by the final problem's bounds above
    return false;
  }
  const std::vector<double> guess = x_;
  x_ = std::move(w.x);
  if (!w.has_multipliers) o.lift_wake(x_);
  if (w.objective_reference > 0) o.set_objective_reference_value(w.objective_reference);
  else o.set_objective_reference(x_);
  if (w.has_multipliers) {
    warm_ = std::move(w.warm);
    have_warm_ = true;
  }
  const std::string kind = w.same_problem ? "a restart at this problem's own solution"
                                          : "another problem's solution, started off its bounds";
  fmt::print("warm start from {}: {}\n", wf, kind);
  try {
    solve(o, "warm_start");
    warm_report_->used = true;
    warm_report_->note = kind;
    return true;
  } catch (const RunError& e) {
    if (!fallback) throw;
    warm_report_->used = false;
    warm_report_->note = "its solve failed; the homotopy ran instead";
    fmt::print("warm start failed ({}); running the homotopy\n", e.what());
    x_ = guess;
    warm_ = NlpWarmStart{};
    have_warm_ = false;
    hold_period_if_asked();
    return false;
  }
}

void HomotopyRun::run_schedule() {
  try {
    run_steps();
  } catch (const RunError& e) {
    // A failure between solves (a wake model that cannot be evaluated at the
    // carried-over point): the last solved step's results are kept.
    if (!last_solved_ || failed_solve_written_) throw;  // a solve that failed wrote its own iterate
    write(*last_solved_, last_x_, "failed");
    throw RunError(fmt::format("{}; the last solved step's results are in {}", e.what(), out_.string()));
  }
}

void HomotopyRun::run_steps() {
  pr_.ni->set_objective_reference(x_);
  double factor = 0;  // the wake factor of the last solved step
  for (const HomotopyStep& step : homotopy_schedule(pr_.settings, has_fictitious_)) {
    if (step.enter_wake_nlp) enter_wake_nlp();
    PeriodicOcp& ocp = step.wake_nlp ? *pr_.full : *pr_.ni;
    if (step.homotopy_controls_free) ocp.set_homotopy_controls_free(*step.homotopy_controls_free);
    if (step.period_fixed) {
      if (*step.period_fixed) ocp.fix_period(true, ocp.nlp().variables()[ocp.period_index()].initial);
      else ocp.fix_period(false, 0);
    }
    if (step.new_objective_reference) ocp.set_objective_reference(x_);
    if (step.rescale_rows) rescale_rows(ocp);
    if (step.weights) {
      const HomotopyWeights& w = *step.weights;
      ocp.weights() = weights(w.power, w.tracking, w.fictitious, w.induction);
    }
    if (!step.solve) {
      if (step.lift_wake) ocp.lift_wake(x_);
      continue;
    }
    if (step.lift_wake) {
      raise_induction(ocp, factor, step.weights->induction, step.name, pr_.settings.induction_halvings);
      factor = step.weights->induction;
    } else {
      solve(ocp, step.name);
    }
  }
}

}  // namespace

// Plan (components, NLPs, the warm-start file), run (warm start or the
// homotopy), report (outputs and replay).
void run_optimize(const Scenario& sc, const fs::path& out, Stage stage, const OptimizeHooks& hooks) {
  const auto& section = sc.root.get_component("optimize");
  if (!section.parameters) throw InputError(sc.file.string() + ": no 'optimize:' section");
  OptimizeProblem pr = plan_problem(sc, section, stage);
  // The caller's solution, else optimize.warm_start's file (absolute: the
  // loader resolves it against the scenario file), else none.
  std::optional<WarmStartSource> warm;
  try {  // "optimize.warm_start: ..." with the key's place in front
    if (hooks.warm_start_solution) warm = WarmStartSource{"the given solution", *hooks.warm_start_solution};
    else if (!pr.settings.warm_start.empty()) warm = warm_start_file(pr.settings.warm_start);
    if (warm) read_warm_start(*warm, pr.final_ocp().nlp());
  } catch (const InputError& e) {
    throw InputError(located(sc, section, e.what()));
  }
  if (stage == Stage::check) return;
  fs::create_directories(out);
  HomotopyRun run(sc, pr, out, hooks);
  run.hold_period_if_asked();
  if (!warm || !run.warm_start(*warm)) run.run_schedule();
  run.report();
}

}  // namespace kitewake
