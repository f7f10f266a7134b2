// kitewake simulate, mode time_marching: the kite DAE integrated in time
// (sim/dae_integrator.hpp) with controls from a time series, coupled with
// the wake it sheds from a vortex-free start (paper B Eq. 18-23 in discrete
// form, sim/wake_marcher.hpp: one element per wing and wake step, shed at the
// step's midpoint, rigid convection fixed at shedding). The induced velocity
// at each wing is updated every half wake step and held in between
// (explicit coupling); the integrator's own steps are adaptive inside.

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>
#include <nlohmann/json.hpp>

#include "kitewake/commands/simulate.hpp"
#include "kitewake/core/atomic_file.hpp"
#include "kitewake/core/error.hpp"
#include "kitewake/io/csv.hpp"
#include "kitewake/io/plot.hpp"
#include "kitewake/sim/dae_integrator.hpp"
#include "kitewake/sim/wake_marcher.hpp"
#include "scenario_components.hpp"
#include "simulate_results.hpp"
#include "simulate_settings.hpp"
#include "wake_series.hpp"

namespace fs = std::filesystem;

namespace kitewake {

namespace {

// A controls table: linear interpolation or a zero-order hold (the value of
// the last sample at or before t, as the piecewise-constant controls of the
// optimizer), held constant outside the table, or repeated every `period`.
class ControlSeries {
 public:
  ControlSeries(const fs::path& file, const std::vector<VariableInfo>& controls, bool hold, double period)
      : hold_(hold), period_(period) {
    std::vector<std::string> cols{"t"};
    for (const auto& c : controls) cols.push_back(c.name);
    const CsvTable t = CsvTable::read(file, cols);
    for (std::size_t r = 0; r < t.rows(); ++r) {
      if (r > 0 && !(t.number(r, "t") > t_.back()))
        throw InputError(fmt::format("{}: t = {} does not increase", t.where(r), t.number(r, "t")));
      t_.push_back(t.number(r, "t"));
      std::vector<double> row;
      for (const auto& c : controls) row.push_back(t.number(r, c.name));
      u_.push_back(row);
    }
    if (t_.empty()) throw InputError(file.string() + ": no control samples");
  }
  void at(double t, std::span<double> u) const {
    if (period_ > 0) t -= period_ * std::floor(t / period_);
    const auto it = std::upper_bound(t_.begin(), t_.end(), t);
    if (it == t_.begin()) return std::copy(u_.front().begin(), u_.front().end(), u.begin()), void();
    if (it == t_.end()) return std::copy(u_.back().begin(), u_.back().end(), u.begin()), void();
    const std::size_t i = static_cast<std::size_t>(it - t_.begin());
    if (hold_) return std::copy(u_[i - 1].begin(), u_[i - 1].end(), u.begin()), void();
    const double s = (t - t_[i - 1]) / (t_[i] - t_[i - 1]);
    for (std::size_t k = 0; k < u.size(); ++k) u[k] = (1 - s) * u_[i - 1][k] + s * u_[i][k];
  }

 private:
  bool hold_;
  double period_;
  std::vector<double> t_;
  std::vector<std::vector<double>> u_;
};

}  // namespace

void run_time_marching(const Scenario& sc, const SimulateSettings& p, const Parameters& keys, const fs::path& out,
                       Stage stage, SimulateResult* result) {
  auto key = [&](const std::string& name) {
    const auto& loc = keys.location(name);
    return (loc.file.empty() ? sc.file.string() : loc.to_string()) + ": simulate." + name;
  };
  // dynamics, and wake with convection or neither: simulate_scenario_rules.
  const bool coupled = sc.has("wake");

  auto model = sc.registry->create_as<KiteDynamics>(sc.root.get_component("dynamics"), ComponentKind::dynamics,
                                                    "kite dynamics");
  const DaeLayout& L = model->layout();
  std::shared_ptr<const ElementWakeModel> wake;
  std::shared_ptr<const ConvectionLaw> conv;
  if (coupled) {
    wake = create_element_wake(sc, "simulate mode time_marching (it sheds the wake element by element)");
    conv = sc.registry->create_as<ConvectionLaw>(sc.root.get_component("convection"), ComponentKind::convection,
                                                 "convection law");
  }
  // Initial state and parameters: nominal values, overridden by name.
  std::vector<double> x, theta;
  for (const auto& v : L.states) x.push_back(v.nominal);
  for (const auto& v : L.parameters) theta.push_back(v.nominal);
  for (const auto& [name, value] : p.initial_state) {
    const double* d = std::get_if<double>(&value);
    const std::int64_t* i = std::get_if<std::int64_t>(&value);
    if (!d && !i) throw InputError(key("initial_state") + "." + name + ": expected a number");
    const double v = d ? *d : static_cast<double>(*i);
    bool found = false;
    for (std::size_t k = 0; k < L.states.size(); ++k)
      if (L.states[k].name == name) x[k] = v, found = true;
    for (std::size_t k = 0; k < L.parameters.size(); ++k) {
      if (L.parameters[k].name != name) continue;
      if (!L.parameters[k].setting.empty())
        throw InputError(key("initial_state") + ": '" + name + "' is the setting dynamics." + L.parameters[k].setting +
                         "; give it there");
      theta[k] = v, found = true;
    }
    if (!found) throw InputError(key("initial_state") + ": '" + name + "' is neither a state nor a parameter of " +
                                 sc.root.get_component("dynamics").type);
  }
  // Inconsistent initial positions (constraints violated) are refused.
  std::vector<double> inv(L.invariants.size());
  model->invariants(x, theta, inv);
  for (std::size_t k = 0; k < inv.size(); ++k)
    if (std::abs(inv[k]) > 1e-3)
      throw InputError(fmt::format("{}: the initial state violates {} by {:.4g} m (tolerance 1e-3 m)", key("initial_state"),
                                   L.invariants[k], inv[k]));

  std::unique_ptr<ControlSeries> controls;
  if (!p.controls.empty()) {
    controls = std::make_unique<ControlSeries>(p.controls, L.controls, p.controls_interpolation == "hold",
                                               p.controls_period);
  }
  std::vector<Vec3<double>> induced(L.wings.size());
  DaeInputs in;
  in.controls = [&](double t, std::span<double> u) {
    if (controls) controls->at(t, u);
    else std::fill(u.begin(), u.end(), 0.0);
  };
  in.induced = [&](double) { return induced; };
  in.theta = theta;
  DaeIntegratorOptions opt;
  opt.rtol = p.rtol;
  opt.atol = p.atol;
  opt.max_step = p.max_step;
  const DaeIntegrator integ(*model, in, opt);
  std::vector<double> xdot(L.states.size(), 0.0), z;
  for (const auto& v : L.algebraics) z.push_back(v.nominal);
  try {
    integ.initialize(0.0, x, xdot, z);
  } catch (const RunError& e) {
    throw InputError(key("initial_state") + ": no consistent start: " + e.what());
  }
  if (stage == Stage::check) return;

  std::vector<std::string> cols{"t"};
  for (const auto* g : {&L.states, &L.algebraics})
    for (const auto& v : *g) cols.push_back(v.name);
  for (const auto& o : L.outputs) cols.push_back(o);
  for (const auto& i : L.invariants) cols.push_back(i);
  for (std::size_t i = 0; i < L.wings.size(); ++i)
    for (const char* c : {"x", "y", "z"}) cols.push_back(fmt::format("induced_{}_{}", c, i + 1));
  std::vector<std::vector<double>> rows;
  std::unique_ptr<MarchedWake> marched;
  if (coupled) marched = std::make_unique<MarchedWake>(wake, conv, p.near_wake_cutoff);
  std::vector<double> u(L.controls.size()), outputs(L.outputs.size());
  std::vector<WingState<double>> ws(L.wings.size());
  const std::vector<Vec3<double>> no_induction(L.wings.size());
  auto args = [&](double t, std::span<const Vec3<double>> w) {
    in.controls(t, u);
    DaeArguments<double> a;
    a.time = t, a.xdot = xdot, a.x = x, a.u = u, a.z = z, a.theta = theta, a.induced = w;
    return a;
  };
  auto record = [&](double t) {
    std::vector<double> row{t};
    row.insert(row.end(), x.begin(), x.end());
    row.insert(row.end(), z.begin(), z.end());
    model->outputs(args(t, induced), outputs);
    row.insert(row.end(), outputs.begin(), outputs.end());
    model->invariants(x, theta, inv);
    row.insert(row.end(), inv.begin(), inv.end());
    for (const auto& w : induced) row.insert(row.end(), {w.x, w.y, w.z});
    rows.push_back(row);
  };
  // The wake's induction at the wings' current positions, held by the DAE
  // until the next update (explicit coupling, every half wake step).
  auto update_induction = [&](double t) {
    if (!coupled) return;
    model->wing_states(args(t, induced), ws);
    for (std::size_t i = 0; i < ws.size(); ++i) induced[i] = marched->induced_velocity(ws[i].position, static_cast<int>(i));
  };

  const double duration = p.duration, every = p.output_interval;
  const double wake_step = p.wake_step;
  const bool induced_apparent_wind = p.induction_in_shedding;
  double t = 0, h = std::min(0.01, opt.max_step), next_out = 0, max_drift = 0;
  int steps = 0, outputs_done = 0;
  // Integrates to `target`, stopping at every output instant on the way.
  // Instants closer than `eps` count as reached: sums of steps carry
  // round-off, and a step of 1e-12 s would fail as too small.
  auto integrate_to = [&](double target) {
    const double eps = 1e-7 * std::max(1.0, std::abs(target));
    while (t < target - eps) {
      if (t >= next_out - eps) {
        record(t);
        next_out = ++outputs_done * every;
      }
      double h_try = std::min(h, std::min(target, next_out) - t);
      integ.advance(t, x, z, h_try);
      h = h_try;
      ++steps;
      model->invariants(x, theta, inv);
      for (double v : inv) max_drift = std::max(max_drift, std::abs(v));
    }
    t = std::max(t, target);
  };
  nlohmann::json summary;
  summary["mode"] = "time_marching";
  summary["dynamics"] = sc.root.get_component("dynamics").type;
  summary["wake_coupled"] = coupled;
  if (coupled) summary["wake_step_s"] = wake_step;
  const auto t0 = std::chrono::steady_clock::now();
  auto finish = [&](const std::string& status) {
    summary["status"] = status;
    summary["final_time_s"] = t;
    summary["steps"] = steps;
    summary["elements"] = marched ? marched->elements().size() : 0;
    summary["max_constraint_drift_m"] = max_drift;
    write_simulate_results(out, "timeseries.csv", {cols, rows}, summary, t0, result);
  };
  try {
    if (!coupled) {
      integrate_to(duration);
    } else {
      // Wake steps of wake_step (the last one shorter): each wing sheds one
      // element from its state at the step's midpoint (MarchedWake), with the
      // kinematic apparent wind unless induction_in_shedding (as the
      // periodic wake of mode periodic_orbit and the optimizer).
      // Step ends k wake_step (not summed, so the run ends at `duration`).
      const double eps = 1e-7 * std::max(1.0, duration);
      const long wake_steps = std::max(1L, static_cast<long>(std::ceil((duration - eps) / wake_step)));
      std::optional<WakeSeries> series;
      if (p.vtk_snapshots > 0) series.emplace(out, p.vtk_snapshots, wake_steps);
      for (long k = 1; t < duration - eps; ++k) {
        double t_end = std::min(duration, static_cast<double>(k) * wake_step);
        if (duration - t_end < eps) t_end = duration;
        const double t_start = t, dt = t_end - t_start;
        update_induction(t);
        integrate_to(t_start + 0.5 * dt);
        update_induction(t);
        model->wing_states(args(t, induced_apparent_wind ? std::span<const Vec3<double>>(induced)
                                                         : std::span<const Vec3<double>>(no_induction)),
                           ws);  // the midpoint states (integrate_to does not touch ws)
        integrate_to(t_end);
        t = t_end;
        marched->step(dt, ws, L.wings);
        if (series) series->after_step(k, *marched);
      }
      if (series) series->at_end(*marched);
      update_induction(t);
    }
    record(t);
  } catch (const RunError& e) {
    summary["error"] = e.what();
    finish("failed");
    throw RunError(fmt::format("time marching stopped at t = {:.6g} s: {} (results up to then are in {})", t, e.what(),
                               out.string()));
  }
  finish("ok");
  PlotFigure fig;
  fig.title = fmt::format("{} over {} s", sc.root.get_component("dynamics").type, duration);
  fig.xlabel = "t [s]";
  const std::size_t first_output = 1 + L.states.size() + L.algebraics.size();
  for (std::size_t k = 0; k < L.outputs.size() + L.invariants.size(); ++k) {
    PlotSeries s{cols[first_output + k], {}, {}, "line"};
    for (const auto& r : rows) s.x.push_back(r[0]), s.y.push_back(r[first_output + k]);
    fig.panels.push_back({cols[first_output + k], {s}});
  }
  write_plot_png(out / "timeseries.png", fig);
}

}  // namespace kitewake
