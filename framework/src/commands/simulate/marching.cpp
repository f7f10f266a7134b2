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
#include <functional>
#include <optional>
#include <nlohmann/json.hpp>

#include "kitewake/commands/simulate.hpp"
#include "kitewake/core/atomic_file.hpp"
#include "kitewake/core/error.hpp"
#include "kitewake/io/csv.hpp"
#include "kitewake/io/plot.hpp"
#include "kitewake/sim/dae_integrator.hpp"
#include "kitewake/sim/wake_marcher.hpp"
#include "../scenario_components.hpp"
#include "results.hpp"
#include "settings.hpp"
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

// The initial state and parameters: the model's nominal values, overridden
// by name from simulate.initial_state (a setting carried as a parameter is
// given as its dynamics key instead).
void initial_values(const SimulateSettings& p, const DaeLayout& L, const std::string& plugin,
                    const std::function<std::string(const std::string&)>& key, std::vector<double>& x,
                    std::vector<double>& theta) {
  for (const auto& v : L.states) x.push_back(v.nominal);
  for (const auto& v : L.parameters) theta.push_back(v.nominal);
  for (const auto& [name, value] : p.initial_state) {
    const std::optional<double> number = option_number(value);
    if (!number) throw InputError(key("initial_state") + "." + name + ": expected a number");
    const double v = *number;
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
    if (!found) throw InputError(key("initial_state") + ": '" + name + "' is neither a state nor a parameter of " + plugin);
  }
}

// One time-marching run: the plan (components, a consistent initial state,
// controls, the integrator; what `check` runs), the march, and the report
// (timeseries.csv, summary.json, timeseries.png). The induced velocity at
// the wings is updated every half wake step and held by the DAE in between.
class TimeMarching {
 public:
  TimeMarching(const Scenario& sc, const SimulateSettings& p, const Parameters& keys);
  TimeMarching(const TimeMarching&) = delete;
  TimeMarching& operator=(const TimeMarching&) = delete;
  // Marches to the end; on a RunError writes what it computed and rethrows.
  void run(const fs::path& out, SimulateResult* result);

 private:
  std::string key(const std::string& name) const;
  DaeArguments<double> args(double t, std::span<const Vec3<double>> w);
  void record(double t);
  void update_induction(double t);
  void integrate_to(double target);
  void march_coupled(const fs::path& out);
  void finish(const std::string& status, const fs::path& out, SimulateResult* result,
              std::chrono::steady_clock::time_point t0);
  void plot(const fs::path& out) const;

  const Scenario& sc_;
  const SimulateSettings& p_;
  const Parameters& keys_;
  bool coupled_;
  std::shared_ptr<KiteDynamics> model_;
  std::shared_ptr<const ElementWakeModel> wake_;
  std::shared_ptr<const ConvectionLaw> conv_;
  std::unique_ptr<ControlSeries> controls_;
  std::vector<double> x_, theta_, xdot_, z_, inv_, u_, outputs_;
  std::vector<Vec3<double>> induced_;
  DaeInputs in_;
  DaeIntegratorOptions opt_;
  std::unique_ptr<DaeIntegrator> integ_;
  std::unique_ptr<MarchedWake> marched_;
  std::vector<WingState<double>> ws_;
  std::vector<std::string> cols_;
  std::vector<std::vector<double>> rows_;
  nlohmann::json summary_;
  double t_ = 0, h_ = 0, next_out_ = 0, max_drift_ = 0;
  int steps_ = 0, outputs_done_ = 0;
};

std::string TimeMarching::key(const std::string& name) const {
  const auto& loc = keys_.location(name);
  return (loc.file.empty() ? sc_.file.string() : loc.to_string()) + ": simulate." + name;
}

TimeMarching::TimeMarching(const Scenario& sc, const SimulateSettings& p, const Parameters& keys)
    : sc_(sc), p_(p), keys_(keys), coupled_(sc.has("wake")) {  // wake with convection or neither: simulate_scenario_rules
  model_ = sc.registry->create_as<KiteDynamics>(sc.root.get_component("dynamics"), ComponentKind::dynamics,
                                                "kite dynamics");
  const DaeLayout& L = model_->layout();
  if (coupled_) {
    wake_ = create_element_wake(sc, "simulate mode time_marching (it sheds the wake element by element)");
    conv_ = sc.registry->create_as<ConvectionLaw>(sc.root.get_component("convection"), ComponentKind::convection,
                                                  "convection law");
  }
  initial_values(p, L, sc.root.get_component("dynamics").type, [this](const std::string& n) { return key(n); }, x_,
                 theta_);
  // Inconsistent initial positions (constraints violated) are refused.
  inv_.resize(L.invariants.size());
  model_->invariants(x_, theta_, inv_);
  for (std::size_t k = 0; k < inv_.size(); ++k)
    if (std::abs(inv_[k]) > 1e-3)
      throw InputError(fmt::format("{}: the initial state violates {} by {:.4g} m (tolerance 1e-3 m)",
                                   key("initial_state"), L.invariants[k], inv_[k]));
  if (!p.controls.empty())
    controls_ = std::make_unique<ControlSeries>(p.controls, L.controls, p.controls_interpolation == "hold",
                                                p.controls_period);
  induced_.resize(L.wings.size());
  in_.controls = [this](double t, std::span<double> u) {
    if (controls_) controls_->at(t, u);
    else std::fill(u.begin(), u.end(), 0.0);
  };
  in_.induced = [this](double) { return induced_; };
  in_.theta = theta_;
  opt_.rtol = p.rtol;
  opt_.atol = p.atol;
  opt_.max_step = p.max_step;
  integ_ = std::make_unique<DaeIntegrator>(*model_, in_, opt_);
  xdot_.assign(L.states.size(), 0.0);
  for (const auto& v : L.algebraics) z_.push_back(v.nominal);
  try {
    integ_->initialize(0.0, x_, xdot_, z_);
  } catch (const RunError& e) {
    throw InputError(key("initial_state") + ": no consistent start: " + e.what());
  }
}

DaeArguments<double> TimeMarching::args(double t, std::span<const Vec3<double>> w) {
  in_.controls(t, u_);
  DaeArguments<double> a;
  a.time = t, a.xdot = xdot_, a.x = x_, a.u = u_, a.z = z_, a.theta = theta_, a.induced = w;
  return a;
}

// A row of timeseries.csv: t, x, z, the outputs, the invariants, the induced velocities.
void TimeMarching::record(double t) {
  std::vector<double> row{t};
  row.insert(row.end(), x_.begin(), x_.end());
  row.insert(row.end(), z_.begin(), z_.end());
  model_->outputs(args(t, induced_), outputs_);
  row.insert(row.end(), outputs_.begin(), outputs_.end());
  model_->invariants(x_, theta_, inv_);
  row.insert(row.end(), inv_.begin(), inv_.end());
  for (const auto& w : induced_) row.insert(row.end(), {w.x, w.y, w.z});
  rows_.push_back(row);
}

// The wake's induction at the wings' current positions, held by the DAE
// until the next update (explicit coupling, every half wake step).
void TimeMarching::update_induction(double t) {
  if (!coupled_) return;
  model_->wing_states(args(t, induced_), ws_);
  for (std::size_t i = 0; i < ws_.size(); ++i)
    induced_[i] = marched_->induced_velocity(ws_[i].position, static_cast<int>(i));
}

// Integrates to `target`, stopping at every output instant on the way.
// Instants closer than `eps` count as reached: sums of steps carry
// round-off, and a step of 1e-12 s would fail as too small.
void TimeMarching::integrate_to(double target) {
  const double eps = 1e-7 * std::max(1.0, std::abs(target));
  while (t_ < target - eps) {
    if (t_ >= next_out_ - eps) {
      record(t_);
      next_out_ = ++outputs_done_ * p_.output_interval;
    }
    double h_try = std::min(h_, std::min(target, next_out_) - t_);
    integ_->advance(t_, x_, z_, h_try);
    h_ = h_try;
    ++steps_;
    model_->invariants(x_, theta_, inv_);
    for (double v : inv_) max_drift_ = std::max(max_drift_, std::abs(v));
  }
  t_ = std::max(t_, target);
}

// Wake steps of wake_step (the last one shorter): each wing sheds one
// element from its state at the step's midpoint (MarchedWake), with the
// kinematic apparent wind unless induction_in_shedding (as the periodic wake
// of mode periodic_orbit and the optimizer). Step ends are k wake_step (not
// summed, so the run ends at `duration`).
void TimeMarching::march_coupled(const fs::path& out) {
  const DaeLayout& L = model_->layout();
  const std::vector<Vec3<double>> no_induction(L.wings.size());
  const double duration = p_.duration, wake_step = p_.wake_step;
  const double eps = 1e-7 * std::max(1.0, duration);
  const long wake_steps = std::max(1L, static_cast<long>(std::ceil((duration - eps) / wake_step)));
  std::optional<WakeSeries> series;
  if (p_.vtk_snapshots > 0) series.emplace(out, p_.vtk_snapshots, wake_steps);
  for (long k = 1; t_ < duration - eps; ++k) {
    double t_end = std::min(duration, static_cast<double>(k) * wake_step);
    if (duration - t_end < eps) t_end = duration;
    const double t_start = t_, dt = t_end - t_start;
    update_induction(t_);
    integrate_to(t_start + 0.5 * dt);
    update_induction(t_);
    model_->wing_states(args(t_, p_.induction_in_shedding ? std::span<const Vec3<double>>(induced_)
                                                          : std::span<const Vec3<double>>(no_induction)),
                        ws_);  // the midpoint states (integrate_to does not touch ws_)
    integrate_to(t_end);
    t_ = t_end;
    marched_->step(dt, ws_, L.wings);
    if (series) series->after_step(k, *marched_);
  }
  if (series) series->at_end(*marched_);
  update_induction(t_);
}

void TimeMarching::run(const fs::path& out, SimulateResult* result) {
  const DaeLayout& L = model_->layout();
  cols_ = {"t"};
  for (const auto* g : {&L.states, &L.algebraics})
    for (const auto& v : *g) cols_.push_back(v.name);
  for (const auto& o : L.outputs) cols_.push_back(o);
  for (const auto& i : L.invariants) cols_.push_back(i);
  for (std::size_t i = 0; i < L.wings.size(); ++i)
    for (const char* c : {"x", "y", "z"}) cols_.push_back(fmt::format("induced_{}_{}", c, i + 1));
  if (coupled_) marched_ = std::make_unique<MarchedWake>(wake_, conv_, p_.near_wake_cutoff);
  u_.resize(L.controls.size()), outputs_.resize(L.outputs.size()), ws_.resize(L.wings.size());
  h_ = std::min(0.01, opt_.max_step);
  summary_["mode"] = "time_marching";
  summary_["dynamics"] = sc_.root.get_component("dynamics").type;
  summary_["wake_coupled"] = coupled_;
  if (coupled_) summary_["wake_step_s"] = p_.wake_step;
  const auto t0 = std::chrono::steady_clock::now();
  try {
    if (!coupled_) integrate_to(p_.duration);
    else march_coupled(out);
    record(t_);
  } catch (const RunError& e) {
    summary_["error"] = e.what();
    finish("failed", out, result, t0);
    throw RunError(fmt::format("time marching stopped at t = {:.6g} s: {} (results up to then are in {})", t_,
                               e.what(), out.string()));
  }
  finish("ok", out, result, t0);
  plot(out);
}

void TimeMarching::finish(const std::string& status, const fs::path& out, SimulateResult* result,
                          std::chrono::steady_clock::time_point t0) {
  summary_["status"] = status;
  summary_["final_time_s"] = t_;
  summary_["steps"] = steps_;
  summary_["elements"] = marched_ ? marched_->elements().size() : 0;
  summary_["max_constraint_drift_m"] = max_drift_;
  write_simulate_results(out, "timeseries.csv", {cols_, rows_}, summary_, t0, result);
}

// timeseries.png: each output and invariant against time.
void TimeMarching::plot(const fs::path& out) const {
  const DaeLayout& L = model_->layout();
  PlotFigure fig;
  fig.title = fmt::format("{} over {} s", sc_.root.get_component("dynamics").type, p_.duration);
  fig.xlabel = "t [s]";
  const std::size_t first_output = 1 + L.states.size() + L.algebraics.size();
  for (std::size_t k = 0; k < L.outputs.size() + L.invariants.size(); ++k) {
    PlotSeries s{cols_[first_output + k], {}, {}, "line"};
    for (const auto& r : rows_) s.x.push_back(r[0]), s.y.push_back(r[first_output + k]);
    fig.panels.push_back({cols_[first_output + k], {s}});
  }
  write_plot_png(out / "timeseries.png", fig);
}

}  // namespace

void run_time_marching(const Scenario& sc, const SimulateSettings& p, const Parameters& keys, const fs::path& out,
                       Stage stage, SimulateResult* result) {
  TimeMarching marching(sc, p, keys);
  if (stage == Stage::check) return;
  marching.run(out, result);
}

}  // namespace kitewake
