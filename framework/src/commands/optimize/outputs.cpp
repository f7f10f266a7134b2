#include "outputs.hpp"

#include "momentum_balance.hpp"

#include <fmt/format.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "kitewake/core/atomic_file.hpp"
#include "kitewake/core/error.hpp"
#include "kitewake/io/csv.hpp"
#include "kitewake/io/plot.hpp"
#include "figures.hpp"
#include "warm_start.hpp"

namespace fs = std::filesystem;

namespace kitewake {

namespace {

// Samples of induced_velocity.csv per collocation interval, beside its nodes.
constexpr int kProfileSamples = 16;

// Where a step's wall time went: the NLP's evaluations (timed by BlockNlp),
// the solver's linear algebra (as the backend reports it) and the rest
// (the solver's own work: line search, updates, scaling, callbacks).
nlohmann::json time_breakdown(const StepReport& s) {
  const EvaluationTiming& t = s.timing;
  const double linear = std::max(0.0, s.result.linear_solver_seconds);
  const double known = t.total() + linear;
  nlohmann::json j = {{"hessian_s", t.hessian.seconds},
                      {"jacobian_s", t.jacobian.seconds},
                      {"constraints_s", t.constraints.seconds},
                      {"objective_and_gradient_s", t.objective.seconds + t.gradient.seconds},
                      {"hessian_evaluations", t.hessian.calls},
                      {"jacobian_evaluations", t.jacobian.calls},
                      {"constraint_evaluations", t.constraints.calls}};
  if (s.result.linear_solver_seconds >= 0) j["linear_solver_s"] = linear;
  j["other_s"] = std::max(0.0, s.wall_s - known);
  return j;
}

// trajectory.csv: every collocation node: t, states, controls, algebraics,
// induced velocities, outputs.
void write_trajectory_csv(const fs::path& out, const DaeLayout& L, const OcpTrajectory& t) {
  // trajectory.csv
  std::vector<std::string> cols{"t"};
  for (const auto& v : L.states) cols.push_back(v.name);
  for (const auto& v : L.controls) cols.push_back(v.name);
  for (const auto& v : L.algebraics) cols.push_back(v.name);
  for (const auto& w : L.wings)
    for (const char* c : {"x", "y", "z"}) cols.push_back(fmt::format("w_{}.{}", w.name, c));
  for (const auto& o : L.outputs) cols.push_back(o);
  std::vector<std::vector<double>> rows;
  for (std::size_t n = 0; n < t.time.size(); ++n) {
    std::vector<double> r{t.time[n]};
    for (const auto* v : {&t.x[n], &t.u[n], &t.z[n], &t.w[n], &t.outputs[n]}) r.insert(r.end(), v->begin(), v->end());
    rows.push_back(std::move(r));
  }
  write_csv(out / "trajectory.csv", cols, rows);
}

// solution.json: every variable by name, with the multipliers (a warm start).
std::string write_solution_json(const fs::path& out, const PeriodicOcp& ocp, const std::vector<double>& x,
                                const std::vector<StepReport>& steps) {
  // solution.json: every variable by name
  const auto& V = ocp.nlp().variables();
  nlohmann::json sol;
  sol["format"] = "kitewake-ocp-solution-1";
  sol["names"] = nlohmann::json::array();
  sol["values"] = nlohmann::json::array();
  for (std::size_t i = 0; i < V.size(); ++i) sol["names"].push_back(V[i].name), sol["values"].push_back(x[i]);
  // Multipliers in SI (independent of the scales of the next run), with the
  // objective reference they belong to, so a warm start restarts near the end.
  sol["objective_reference"] = ocp.objective_reference();
  if (!steps.empty() && steps.back().result.lambda.size() == ocp.nlp().constraints_info().size() &&
      steps.back().result.z_lower.size() == V.size()) {
    const auto& r = steps.back().result;
    const auto& C = ocp.nlp().constraints_info();
    for (std::size_t k = 0; k < C.size(); ++k)
      sol["constraint_names"].push_back(C[k].name), sol["lambda"].push_back(r.lambda[k] / C[k].scale);
    for (std::size_t i = 0; i < V.size(); ++i)
      sol["z_lower"].push_back(r.z_lower[i] / V[i].scale), sol["z_upper"].push_back(r.z_upper[i] / V[i].scale);
    // What it solved, so that a restart from it is told from a neighbour's.
    std::vector<double> g;
    ocp.nlp().evaluate_si(x, g);
    sol["problem_digest"] = problem_digest(ocp.nlp());
    sol["constraint_values"] = g;
  }
  std::string text = sol.dump() + "\n";
  write_file_atomically(out / "solution.json", text);
  return text;
}

// summary.json: the run's figures (RunSummary) and what people read.
std::string write_summary_json(const fs::path& out, const PeriodicOcp& ocp, const std::vector<double>& x,
                               const OcpTrajectory& t, const std::vector<StepReport>& steps, double wall_s,
                               const std::string& status, const std::optional<RunWarmStart>& warm_start,
                               std::optional<double> air_density) {
  const DaeLayout& L = ocp.model().layout();
  // summary.json: the run's figures that sweep reads back (RunSummary), then
  // what people read (the time breakdown, violations, every output's average).
  RunSummary rs;
  rs.status = status;
  for (const auto& s : steps) {
    rs.iterations += s.result.iterations, rs.cpu_s += s.result.cpu_seconds;
    rs.steps.push_back({s.name, to_string(s.result.status), s.result.solver_status, s.result.iterations,
                        s.result.cpu_seconds, s.wall_s, s.final_nlp, s.result.objective});
  }
  rs.wall_s = wall_s;
  rs.variables = ocp.nlp().num_variables();
  rs.constraints = ocp.nlp().num_constraints();
  rs.jacobian_nonzeros = ocp.nlp().jacobian_pattern().nnz();
  rs.wake_blocks = ocp.wake_blocks();
  rs.warm_start = warm_start;
  // The averages of every output (Radau quadrature); the tether force and the
  // wings' airspeed by their roles in the layout.
  nlohmann::json avg;
  std::vector<double> averages;
  for (std::size_t o = 0; o < L.outputs.size(); ++o) {
    averages.push_back(ocp.average_output(x, static_cast<int>(o)));
    avg[L.outputs[o]] = averages.back();
  }
  rs.objective = ocp.settings().objective_output;
  const int objective = ocp.output_index(rs.objective);
  if (!L.output_units.empty()) rs.objective_unit = L.output_units[objective];
  rs.avg_objective = averages[objective];
  if (L.tether_force_output >= 0) rs.avg_tether_force_N = averages[L.tether_force_output];
  double airspeed = 0;
  int nair = 0;
  for (const auto& w : L.wings)
    if (w.airspeed_output >= 0) airspeed += averages[w.airspeed_output], ++nair;
  if (nair > 0) rs.avg_airspeed_mps = airspeed / nair;
  (ocp.settings().role_reversal ? rs.half_period_s : rs.period_s) = t.period;
  for (std::size_t k = 0; k < L.parameters.size(); ++k)  // the design parameters (settings are the scenario's)
    if (L.parameters[k].setting.empty()) rs.parameters[L.parameters[k].name] = t.theta[k];

  nlohmann::json summary;
  write_run_summary(rs, summary);
  for (std::size_t k = 0; k < steps.size(); ++k) summary["steps"][k]["time_breakdown"] = time_breakdown(steps[k]);
  summary["threads"] = omp_get_max_threads();  // the evaluation's OpenMP threads (results do not depend on it)
  summary["hessian_nonzeros"] = ocp.nlp().hessian_pattern().nnz();
  // The largest violation in the solver's scaled units (what its tolerance
  // bounds), where it is, and its size in the row's own SI unit.
  const BlockNlp::Violation v = ocp.nlp().max_violation(x);
  summary["max_violation"] = v.scaled;
  summary["max_violation_at"] = v.where;
  summary["max_violation_si"] = v.si;
  summary["averages"] = avg;
  // With several loops, the objective's average over each one (how the loops differ).
  if (ocp.settings().loops_per_period > 1) summary["loop_averages"] = ocp.loop_averages(x, objective);
  // The largest induced speed at a wing: above the wings' average airspeed
  // an orbit rides a vortex core, the runaway of a wake whose strength grows
  // with the airspeed it induces, not a physical optimum; said on standard
  // error too.
  if (ocp.settings().induction && !t.w.empty()) {
    double w_max = 0;
    for (const auto& w : t.w)
      for (std::size_t c = 0; c + 2 < w.size(); c += 3)
        w_max = std::max(w_max, std::sqrt(w[c] * w[c] + w[c + 1] * w[c + 1] + w[c + 2] * w[c + 2]));
    summary["max_induced_speed_mps"] = w_max;
    const ElementApproach a = ocp.closest_element_approach(x);
    if (a.wing >= 0) {
      summary["closest_element"] = {{"distance_m", a.distance_m}, {"spacing_m", a.spacing_m},
                                    {"spacings", a.ratio()}, {"time_s", a.time_s},
                                    {"wing", L.wings[a.wing].name}};
      if (a.ratio() < 0.5)
        fmt::print(stderr,
                   "warning: {} passes {:.3g} m from an element (its centre or a trailing filament) that stands "
                   "for {:.3g} m of wake (t = {:.4g} s): closer than half an element spacing the element sum "
                   "does not represent the continuous wake; more wake_elements or a larger core\n",
                   L.wings[a.wing].name, a.distance_m, a.spacing_m, a.time_s);
    }
    if (rs.avg_airspeed_mps && w_max > *rs.avg_airspeed_mps)
      fmt::print(stderr,
                 "warning: the induced velocity at a wing reaches {:.4g} m/s, above the average airspeed {:.4g} m/s: "
                 "the orbit rides a vortex core (the wake's self-induction run away), not a physical optimum\n",
                 w_max, *rs.avg_airspeed_mps);
  }
  // The orbit as an actuator disk (momentum_balance.hpp): the wake model's
  // mean induction beside momentum theory's for the orbit's thrust.
  if (const auto m = air_density ? momentum_balance(ocp, t, *air_density) : std::nullopt) {
    nlohmann::json j{{"thrust_N", m->thrust_N},
                     {"loop_area_m2", m->area_m2},
                     {"wind_mps", m->wind_mps},
                     {"thrust_coefficient", m->thrust_coefficient}};
    if (m->axial_induction) j["momentum_induced_along_wind_mps"] = -*m->axial_induction * m->wind_mps;
    if (ocp.settings().induction) j["induced_along_wind_mps"] = m->induced_along_wind_mps;
    summary["momentum_balance"] = j;
    if (ocp.settings().induction && m->thrust_coefficient > 1)
      fmt::print(stderr,
                 "warning: the loop carries a thrust coefficient C_T = {:.3g} (tether force {:.4g} N along the wind "
                 "over {:.4g} m^2 of loop): no steady flow through a disk carries more than C_T = 1, and the wake "
                 "model's mean induced velocity along the wind ({:.3g} m/s) does not hold the wind back as that "
                 "thrust must\n",
                 m->thrust_coefficient, m->thrust_N, m->area_m2, m->induced_along_wind_mps);
  }
  for (std::size_t k = 0; k < L.parameters.size(); ++k)
    if (L.parameters[k].setting.empty()) summary[L.parameters[k].name + "_" + L.parameters[k].unit] = t.theta[k];
  std::string text = summary.dump(2) + "\n";
  write_file_atomically(out / "summary.json", text);
  return text;

}

// orbit.csv (simulate's trajectory format, from the layout's roles) and the
// figures (figures.hpp).
void write_orbit_files(const fs::path& out, const PeriodicOcp& ocp, const std::vector<double>& x, PlotProcess* plots,
                       const OcpTrajectory& t) {
  const DaeLayout& L = ocp.model().layout();
  // orbit.csv in simulate's format over the full loop (role reversal: the
  // second half is the first with the wings swapped).
  // The columns come from the layout's roles: each wing's position, C_L and
  // roll states, and the moving anchor.
  std::vector<int> pos, cl, psi;
  for (const auto& w : L.wings)
    pos.push_back(w.position_index), cl.push_back(w.lift_coefficient_index), psi.push_back(w.roll_index);
  const int nw = static_cast<int>(L.wings.size());
  const int anchor = L.anchor_position_index;
  const bool simulate_format = writes_orbit_csv(L);
  if (simulate_format) {
    std::vector<std::string> oc{"t"};
    for (int i = 0; i < nw; ++i)
      for (const char* c : {"x", "y", "z", "CL", "psi"}) oc.push_back(fmt::format("{}{}", c, i + 1));
    if (anchor >= 0) oc.insert(oc.end(), {"xa", "ya", "za"});
    std::vector<std::vector<double>> orows;
    const int halves = period_halves(L, ocp.settings());  // a one-wing model: its half period only
    for (int h = 0; h < halves; ++h)
      for (std::size_t n = 0; n < t.time.size(); ++n) {
        if (h == 1 && n + 1 == t.time.size()) continue;  // the loop's end is its start
        std::vector<double> r{t.time[n] + h * t.period};
        for (int i = 0; i < nw; ++i) {
          const int src = source_wing(halves, i, h);
          for (int c = 0; c < 3; ++c) r.push_back(t.x[n][pos[src] + c]);
          r.push_back(t.x[n][cl[src]]), r.push_back(t.x[n][psi[src]]);
        }
        if (anchor >= 0)
          for (int c = 0; c < 3; ++c) r.push_back(t.x[n][anchor + c]);
        orows.push_back(std::move(r));
      }
    write_csv(out / "orbit.csv", oc, orows);
  }
  // induced_velocity.csv: what the element wake's rows sum, at the nodes and
  // between them (paper B Fig. 12's quantity; the window's jumps show there).
  std::vector<std::vector<double>> w_rows;
  if (const auto profile = ocp.induced_velocity_profile(x, kProfileSamples); !profile.time.empty()) {
    w_rows = induced_velocity_rows(L, ocp.settings(), t.period, profile);
    std::vector<std::string> wc{"t", "node"};
    for (const auto& w : L.wings)
      for (const char* c : {"x", "y", "z"}) wc.push_back(fmt::format("w_{}.{}", w.name, c));
    write_csv(out / "induced_velocity.csv", wc, w_rows);
  }
  // Plots: the orbit seen from downwind (Fig. 10), in 3-D with the element
  // wake, and the induced velocity at the wings over the period (Fig. 12).
  try {
    const OcpSettings& s = ocp.settings();
    const int objective = ocp.output_index(s.objective_output);
    const std::string title =
        fmt::format("Optimal orbit, T = {:.3f} s, average {} = {:.4g}{} (seen from downwind)", t.period,
                    s.objective_output, ocp.average_output(x, objective),
                    L.output_units.empty() ? "" : " " + L.output_units[objective]);
    std::vector<PlotJob> figures{{out / "orbit.png", orbit_figure(L, s, t, title)}};
    if (std::all_of(pos.begin(), pos.end(), [](int p) { return p >= 0; }))
      figures.push_back({out / "orbit_3d.png", orbit_and_wake_figure(L, s, t)});
    if (simulate_format && !w_rows.empty())
      figures.push_back({out / "induced_velocity.png", induced_velocity_figure(L, s, w_rows)});
    if (L.reel_speed_index >= 0 && nw == 1) {
      figures.push_back({out / "cycle.png", pumping_cycle_figure(L, t)});
      figures.push_back({out / "reeling.png", reeling_figure(L, t)});
    }
    write_plot_pngs(figures, plots);
  } catch (const RunError& e) {
    fmt::print(stderr, "warning: {}\n", e.what());
  }
}

}  // namespace

bool writes_orbit_csv(const DaeLayout& L) {
  return L.wings.size() <= 2 && std::all_of(L.wings.begin(), L.wings.end(), [](const WingInfo& w) {
           return w.position_index >= 0 && w.lift_coefficient_index >= 0 && w.roll_index >= 0;
         });
}

WrittenOutputs write_outputs(const fs::path& out, const PeriodicOcp& ocp, const std::vector<double>& x,
                             const std::vector<StepReport>& steps, double wall_s, const std::string& status,
                             const std::optional<RunWarmStart>& warm_start, std::optional<double> air_density,
                             PlotProcess* plots) {
  WrittenOutputs w;
  w.trajectory = ocp.trajectory(x);
  write_trajectory_csv(out, ocp.model().layout(), w.trajectory);
  w.solution_json = write_solution_json(out, ocp, x, steps);
  w.summary_json = write_summary_json(out, ocp, x, w.trajectory, steps, wall_s, status, warm_start, air_density);
  write_orbit_files(out, ocp, x, plots, w.trajectory);
  return w;
}

}  // namespace kitewake
