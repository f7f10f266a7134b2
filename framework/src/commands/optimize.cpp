#include "kitewake/commands/optimize.hpp"

#include <fmt/format.h>

#include <chrono>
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
#include "kitewake/io/input_file.hpp"
#include "optimize_replay.hpp"
#include "homotopy_schedule.hpp"
#include "optimize_outputs.hpp"
#include "run_summary.hpp"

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
    b.integer("intervals", ocp(&OcpSettings::intervals), "Collocation intervals N.").at_least(1).at_most(200);
    b.integer("degree", ocp(&OcpSettings::degree), "Radau IIA collocation degree d.").at_least(1).at_most(9);
    b.choice("periodicity", ocp(&OcpSettings::role_reversal), "role_reversal", "periodic",
             "role_reversal: optimize half a loop and match each wing's end state to the other's start "
             "(paper B Eq. 60; needs a model with a symmetry map); periodic: x(T) = x(0).");
    b.string("objective_output", ocp(&OcpSettings::objective_output),
             "The model output whose average is maximized (Eq. 35).");
    b.real("period_min", ocp(&OcpSettings::period_min), "s",
           "Lower bound on T (the half period with role reversal; Table 2).")
        .above(0);
    b.real("period_max", ocp(&OcpSettings::period_max), "s", "Upper bound on T.").above(0);
    b.real("period_initial", ocp(&OcpSettings::period_initial), "s",
           "Initial T; 0 takes it from the model's guess orbit.")
        .at_least(0);
    b.string("phase_fix", ocp(&OcpSettings::phase_fix), "A state fixed at 0 at t = 0 to remove the time shift (e.g. dq0.y).");
    b.boolean("induction", ocp(&OcpSettings::induction),
              "Include the wake (the `wake:` and `convection:` components); false is the no-induction (NI) case.");
    b.integer("wake_elements", ocp(&OcpSettings::wake_elements),
              "M: wake elements per wing per period T (a multiple of intervals).")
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
    b.boolean("induction_in_shedding", ocp(&OcpSettings::induction_in_shedding),
              "Shed elements with the apparent wind including the induced velocity (default: kinematic, as AWEbox).");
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
           "The barrier parameter a warm-started wake step starts from (Ipopt's mu_init there): small, since the "
           "iterate is already near the wake optimum; a larger value moves it further from the carried-over point.")
        .above(0);
    b.real("fictitious_penalty", &S::fictitious_penalty, "1",
           "Weight on the squared scaled fictitious forces in the power step.")
        .at_least(0);
    b.string("warm_start", &S::warm_start,
             "A solution.json of the same problem to start from (skips the homotopy); relative to this file.")
        .relative_to_file();
    b.boolean("warm_start_fallback", &S::warm_start_fallback,
              "If the warm start does not cover every variable with its multipliers (a different discretization), "
              "or its solve fails, run the homotopy instead (what `kitewake sweep` asks for when it starts a case "
              "from its neighbour).");
    // Rules across settings, each placed at its own key.
    for (const char* key : {"intervals", "degree", "period_max", "period_initial", "wake_elements", "window_intervals",
                            "window_neighbours", "duplicates"})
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

OptimizeSettings read_optimize_settings(const Parameters& section) { return binding().read(section); }

namespace {

// Values for `nlp`'s variables from (names, values); missing ones keep their
// initial value. Returns the count of missing ones.
int by_name(const std::vector<std::string>& names, const std::vector<double>& values, const BlockNlp& nlp,
            std::vector<double>& x, std::string* first_missing = nullptr) {
  std::unordered_map<std::string, double> map;
  for (std::size_t i = 0; i < names.size(); ++i) map[names[i]] = values[i];
  x.clear();
  int missing = 0;
  for (const auto& v : nlp.variables()) {
    const auto it = map.find(v.name);
    if (it == map.end()) {
      if (missing++ == 0 && first_missing) *first_missing = v.name;
      x.push_back(v.initial);
    } else {
      x.push_back(it->second);
    }
  }
  return missing;
}

std::vector<std::string> names_of(const BlockNlp& nlp) {
  std::vector<std::string> n;
  for (const auto& v : nlp.variables()) n.push_back(v.name);
  return n;
}

struct WarmStartFile {
  std::vector<double> x;
  double objective_reference = 0;
  int missing = 0;  // variables of this problem not in the file
  bool has_multipliers = false;
  NlpWarmStart warm;  // scaled for `nlp`
};

WarmStartFile read_warm_start(const fs::path& file, const BlockNlp& nlp) {
  // A solution is one compact JSON line: no line limit.
  const std::string text = read_input_file(file, "optimize.warm_start", {kMaxInputFileBytes, 0});
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const std::exception& e) {
    throw InputError("optimize.warm_start: " + file.string() + " is not JSON: " + e.what());
  }
  if (!j.contains("names") || !j.contains("values") || j["names"].size() != j["values"].size())
    throw InputError("optimize.warm_start: " + file.string() + " is not a kitewake solution file");
  std::vector<std::string> names;
  std::vector<double> values;
  for (std::size_t i = 0; i < j["names"].size(); ++i)
    names.push_back(j["names"][i].get<std::string>()), values.push_back(j["values"][i].get<double>());
  std::vector<double> x;
  std::string first_missing;
  const int missing = by_name(names, values, nlp, x, &first_missing);
  if (missing == static_cast<int>(nlp.variables().size()))
    throw InputError("optimize.warm_start: " + file.string() + " shares no variable with this problem");
  if (missing > 0)
    fmt::print("warm start: {} variables not in {} (first: {}); those keep the guess\n", missing, file.string(),
               first_missing);
  WarmStartFile w;
  w.missing = missing;
  w.x = std::move(x);
  w.objective_reference = j.value("objective_reference", 0.0);
  if (missing == 0 && j.contains("lambda") && j.contains("constraint_names")) {
    std::unordered_map<std::string, double> lam;
    for (std::size_t k = 0; k < j["lambda"].size(); ++k) lam[j["constraint_names"][k].get<std::string>()] = j["lambda"][k].get<double>();
    const auto& C = nlp.constraints_info();
    const auto& V = nlp.variables();
    bool all = C.size() == lam.size();
    for (std::size_t k = 0; k < C.size() && all; ++k) {
      const auto it = lam.find(C[k].name);
      if (it == lam.end()) all = false;
      else w.warm.lambda.push_back(it->second * C[k].scale);
    }
    if (all && j["z_lower"].size() == V.size()) {
      for (std::size_t i = 0; i < V.size(); ++i)
        w.warm.z_lower.push_back(j["z_lower"][i].get<double>() * V[i].scale),
            w.warm.z_upper.push_back(j["z_upper"][i].get<double>() * V[i].scale);
      w.has_multipliers = true;
      w.warm.barrier = 1e-6;
    }
  }
  return w;
}

}  // namespace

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

void run_optimize(const Scenario& sc, const fs::path& out, Stage stage) {
  const auto& section = sc.root.get_component("optimize");
  if (!section.parameters) throw InputError(sc.file.string() + ": no 'optimize:' section");
  const Parameters& p = *section.parameters;
  if (!sc.has("dynamics")) throw InputError(located(sc, section, "optimize needs a `dynamics:` component"));
  if (!sc.has("solver")) throw InputError(located(sc, section, "optimize needs a `solver:` component (ipopt or nlopt)"));
  auto model = sc.registry->create_as<KiteDynamics>(sc.root.get_component("dynamics"), ComponentKind::dynamics,
                                                    "kite dynamics");
  auto solver = sc.registry->create_as<NlpBackend>(sc.root.get_component("solver"), ComponentKind::solver, "NLP backend");
  const OptimizeSettings settings = read_optimize_settings(p);
  const OcpSettings& s = settings.ocp;
  std::shared_ptr<const ElementWakeModel> wake;
  std::shared_ptr<const ConvectionLaw> conv;
  if (s.induction) {
    if (!sc.has("wake")) throw InputError(located(sc, section, "optimize.induction: true needs a `wake:` component"));
    if (!sc.has("convection"))
      throw InputError(located(sc, section, "optimize.induction: true needs a `convection:` component"));
    wake = sc.registry->create_as<ElementWakeModel>(sc.root.get_component("wake"), ComponentKind::wake,
                                                     "element wake (vortex loops or dipoles)");
    conv = sc.registry->create_as<ConvectionLaw>(sc.root.get_component("convection"), ComponentKind::convection,
                                                 "convection law");
  }

  const auto t0 = std::chrono::steady_clock::now();
  auto build = [&](bool induction) {
    OcpSettings si = s;
    si.induction = induction;
    const auto b0 = std::chrono::steady_clock::now();
    std::unique_ptr<PeriodicOcp> o;
    try {
      o = std::make_unique<PeriodicOcp>(model, induction ? wake : nullptr, induction ? conv : nullptr, si);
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
  // The steps without wake run on the (much smaller) no-induction NLP; its
  // solution carries over to the wake NLP by variable name.
  std::unique_ptr<PeriodicOcp> ni = build(false);
  std::unique_ptr<PeriodicOcp> full = s.induction ? build(true) : nullptr;
  const std::string& warm_file = settings.warm_start;
  const fs::path warm_path = warm_file;  // absolute: the loader resolves it against the scenario file
  if (stage == Stage::check) {
    if (!warm_file.empty()) read_warm_start(warm_path, full ? full->nlp() : ni->nlp());
    return;
  }
  fs::create_directories(out);

  const bool has_fictitious = [&] {
    for (const auto& u : model->layout().controls)
      if (u.homotopy) return true;
    return false;
  }();
  const double reg = settings.regularization;
  const double design_reg = settings.design_regularization;
  auto weights = [&](double power, double tracking, double fictitious, double induction) {
    return OcpWeights{power, tracking, fictitious, reg, induction, design_reg};
  };
  std::vector<double> x = ni->initial();
  std::vector<StepReport> steps;
  std::optional<RunWarmStart> warm_report;  // summary.json's warm_start
  NlpWarmStart warm;
  bool have_warm = false;
  const double wake_barrier = settings.wake_barrier;
  PeriodicOcp* final_ocp = full ? full.get() : ni.get();
  auto solve = [&](PeriodicOcp& ocp, const std::string& name) {
    ocp.set_initial(x);
    fmt::print("---- homotopy step: {} ----\n", name);
    ocp.nlp().reset_timing();
    const auto w0 = std::chrono::steady_clock::now();
    NlpResult r = solver->solve(ocp.nlp(), have_warm ? &warm : nullptr);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
    if (!r.x.empty()) x = ocp.nlp().to_si(r.x);
    warm.lambda = r.lambda, warm.z_lower = r.z_lower, warm.z_upper = r.z_upper;
    warm.barrier = &ocp == full.get() ? wake_barrier : 0.0;
    have_warm = !r.lambda.empty();
    fmt::print("step {}: {} ({}), {} iterations, {:.2f} s CPU, {:.2f} s wall\n", name, to_string(r.status),
               r.solver_status, r.iterations, r.cpu_seconds, wall);
    steps.push_back({name, r, wall, &ocp == final_ocp, ocp.nlp().timing()});
    const auto& t = steps.back().timing;
    fmt::print("  wall: Hessian {:.2f} s ({} evaluations), Jacobian {:.2f} s, constraints and objective {:.2f} s, "
               "linear solver {}, other {:.2f} s\n",
               t.hessian.seconds, t.hessian.calls, t.jacobian.seconds,
               t.constraints.seconds + t.objective.seconds + t.gradient.seconds,
               r.linear_solver_seconds >= 0 ? fmt::format("{:.2f} s", r.linear_solver_seconds) : std::string("?"),
               std::max(0.0, wall - t.total() - std::max(0.0, r.linear_solver_seconds)));
    std::fflush(stdout);
    if (!converged(r.status)) {
      const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      write_outputs(out, ocp, x, steps, total, to_string(r.status), warm_report);
      throw RunError(fmt::format("optimize: homotopy step '{}' did not converge ({}: {}){}; the last iterate is in {}",
                                 name, to_string(r.status), r.solver_status,
                                 ocp.nlp().last_error.empty() ? "" : " - " + ocp.nlp().last_error, out.string()));
    }
  };
  // Onto the wake NLP by name: variables, bound multipliers, row scales and
  // constraint multipliers of the rows both have; the wake's own rows are
  // scaled at the carried-over point and start with zero multipliers.
  auto to_full = [&] {
    std::vector<double> xf, zl, zu;
    const auto vn = names_of(ni->nlp());
    by_name(vn, x, full->nlp(), xf);
    x = std::move(xf);
    full->set_initial(x);
    // The wake rows are velocities (m/s), the dynamics rows forces (up to
    // 1e7 N): every row is scaled to a largest Jacobian entry of 1 here, or
    // the solver chases force residuals at round-off. Multipliers follow:
    // lambda_scaled = lambda_SI * scale.
    full->nlp().autoscale_rows(x);
    std::unordered_map<std::string, int> row;
    const auto& nc = ni->nlp().constraints_info();
    for (std::size_t r = 0; r < nc.size(); ++r) row[nc[r].name] = static_cast<int>(r);
    auto& fc = full->nlp().constraints_info();
    std::vector<double> lam(fc.size(), 0.0);
    for (std::size_t r = 0; r < fc.size(); ++r)
      if (auto it = row.find(fc[r].name); it != row.end() && have_warm)
        lam[r] = warm.lambda[it->second] * fc[r].scale / nc[it->second].scale;
    if (have_warm) {
      std::vector<double> zl0 = warm.z_lower, zu0 = warm.z_upper;
      by_name(vn, zl0, full->nlp(), zl);
      by_name(vn, zu0, full->nlp(), zu);
      const auto& fv = full->nlp().variables();
      for (std::size_t i = 0; i < fv.size(); ++i)
        if (std::find(vn.begin(), vn.end(), fv[i].name) == vn.end()) zl[i] = zu[i] = 0.0;
      warm.lambda = lam, warm.z_lower = zl, warm.z_upper = zu;
      warm.barrier = wake_barrier;
    }
  };

  const bool hold_period = s.induction && settings.hold_period_for_wake;
  if (hold_period && full) full->fix_period(true, full->nlp().variables()[full->period_index()].initial);
  const bool fallback = settings.warm_start_fallback;
  bool warm_started = false;
  if (!warm_file.empty()) {
    const fs::path& wf = warm_path;
    warm_report = RunWarmStart{wf.string(), std::nullopt, ""};
    PeriodicOcp& o = *final_ocp;
    if (full) o.nlp().autoscale_rows(read_warm_start(wf, o.nlp()).x);  // the wake rows, as in the homotopy
    auto w = read_warm_start(wf, o.nlp());
    if (fallback && (w.missing > 0 || !w.has_multipliers)) {
      warm_report->used = false;
      warm_report->note = w.missing > 0 ? fmt::format("{} variables of this problem are not in it", w.missing)
                                          : std::string("its rows differ from this problem's (no multipliers for them)");
      fmt::print("warm start from {} not used ({}); running the homotopy\n", wf.string(),
                 warm_report->note);
    } else {
      const std::vector<double> guess = x;
      x = std::move(w.x);
      o.set_homotopy_controls_free(false);
      o.fix_period(false, 0);
      o.weights() = weights(1, 0, 0, 1);
      if (!w.has_multipliers) o.lift_wake(x);
      if (w.objective_reference > 0) o.set_objective_reference_value(w.objective_reference);
      else o.set_objective_reference(x);
      if (w.has_multipliers) {
        warm = std::move(w.warm);
        have_warm = true;
      }
      try {
        solve(o, "warm_start");
        warm_started = true;
        warm_report->used = true;
      } catch (const RunError& e) {
        if (!fallback) throw;
        warm_report->used = false;
        warm_report->note = "its solve failed; the homotopy ran instead";
        fmt::print("warm start failed ({}); running the homotopy\n", e.what());
        x = guess;
        have_warm = false;
        if (hold_period && full) full->fix_period(true, full->nlp().variables()[full->period_index()].initial);
      }
    }
  }
  if (!warm_started) {
    ni->set_objective_reference(x);
    // The homotopy (homotopy_schedule.hpp): each step's changes, in order, then its solve.
    for (const HomotopyStep& step : homotopy_schedule(settings, has_fictitious)) {
      if (step.enter_wake_nlp) to_full();
      PeriodicOcp& ocp = step.wake_nlp ? *full : *ni;
      if (step.homotopy_controls_free) ocp.set_homotopy_controls_free(*step.homotopy_controls_free);
      if (step.period_fixed) {
        if (*step.period_fixed) ocp.fix_period(true, ocp.nlp().variables()[ocp.period_index()].initial);
        else ocp.fix_period(false, 0);
      }
      if (step.new_objective_reference) ocp.set_objective_reference(x);
      if (step.weights) {
        const HomotopyWeights& w = *step.weights;
        ocp.weights() = weights(w.power, w.tracking, w.fictitious, w.induction);
      }
      if (step.lift_wake) ocp.lift_wake(x);
      if (!step.solve) continue;
      if (step.lift_wake)
        fmt::print("induction factor {:g}: largest induced velocity at a wing {:.3g} m/s\n", step.weights->induction,
                   ocp.max_induced_velocity(x));
      solve(ocp, step.name);
    }
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  write_outputs(out, *final_ocp, x, steps, wall, "solved", warm_report);
  if (!write_replay(out, sc, *final_ocp, final_ocp->trajectory(x), s.induction))
    fmt::print("no replay.yaml: role reversal on a model without a control symmetry\n");
}

}  // namespace kitewake
