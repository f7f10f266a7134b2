#include "kitewake/commands/simulate.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <optional>
#include <cstdio>
#include <functional>
#include <nlohmann/json.hpp>

#include "kitewake/core/atomic_file.hpp"
#include "kitewake/core/error.hpp"
#include "kitewake/io/csv.hpp"
#include "kitewake/io/plot.hpp"
#include "kitewake/io/vtk.hpp"
#include "kitewake/kernels/wing_aerodynamics.hpp"
#include "kitewake/sim/periodic_wake.hpp"
#include "kitewake/sim/steady_orbit_wake.hpp"
#include "kitewake/sim/wake_marcher.hpp"
#include "../scenario_components.hpp"
#include "wake_series.hpp"
#include "results.hpp"
#include "settings.hpp"

namespace fs = std::filesystem;

namespace kitewake {

namespace {

Vec3<double> vec(const std::vector<double>& v) { return {v[0], v[1], v[2]}; }

// "file:line:col: simulate.KEY" (the section's place for a default).
std::string located_key(const Scenario& sc, const Parameters& p, const std::string& key) {
  const SourceLocation& at = p.given(key) ? p.location(key) : SourceLocation{};
  return (at.file.empty() ? sc.file.string() : at.to_string()) + ": simulate." + key;
}

std::vector<PeriodicWing> read_orbit(const SimulateSettings& p, const WingInfo& info) {
  const int n = p.wings;
  const bool moving = p.anchor == "moving";
  std::vector<std::string> cols{"t"};
  for (int i = 1; i <= n; ++i)
    for (const char* c : {"x", "y", "z", "CL", "psi"}) cols.push_back(fmt::format("{}{}", c, i));
  if (moving) cols.insert(cols.end(), {"xa", "ya", "za"});
  const fs::path file = p.trajectory;
  const CsvTable t = CsvTable::read(file, cols);
  const double period = p.period;
  std::vector<double> ts;
  for (std::size_t r = 0; r < t.rows(); ++r) {
    if (r > 0 && !(t.number(r, "t") > ts.back()))
      throw InputError(fmt::format("{}: t = {} does not increase", t.where(r), t.number(r, "t")));
    ts.push_back(t.number(r, "t"));
  }
  if (ts.size() < 4) throw InputError(file.string() + ": a periodic orbit needs at least 4 samples");
  if (!(ts.back() - ts.front() < period))
    throw InputError(fmt::format("{}: the samples span {} s, a period or more (period {} s)", file.string(),
                                 ts.back() - ts.front(), period));
  std::vector<PeriodicWing> wings;
  for (int i = 1; i <= n; ++i) {
    std::vector<Vec3<double>> q;
    std::vector<double> cl, psi;
    for (std::size_t r = 0; r < t.rows(); ++r) {
      q.push_back({t.number(r, fmt::format("x{}", i)), t.number(r, fmt::format("y{}", i)), t.number(r, fmt::format("z{}", i))});
      cl.push_back(t.number(r, fmt::format("CL{}", i)));
      psi.push_back(t.number(r, fmt::format("psi{}", i)));
    }
    PeriodicWing w{PrescribedTrajectory(ts, q, cl, psi, period), info};
    w.wing.name = fmt::format("wing{}", i);
    if (moving) {
      std::vector<Vec3<double>> a;
      for (std::size_t r = 0; r < t.rows(); ++r) a.push_back({t.number(r, "xa"), t.number(r, "ya"), t.number(r, "za")});
      w.trajectory.set_anchor(ts, a, period);
    } else {
      w.trajectory.set_anchor(vec(p.tether_anchor));
    }
    wings.push_back(std::move(w));
  }
  return wings;
}

// Prints progress to stderr for runs longer than a few seconds.
class Progress {
 public:
  explicit Progress(std::string what) : what_(std::move(what)), start_(std::chrono::steady_clock::now()) {}
  void update(std::size_t done, std::size_t total) {
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    if (s < 3 || done == total) return;
    if (s - last_ < 1) return;
    last_ = s;
    std::fprintf(stderr, "\r%s: %zu/%zu (%.0f%%), %.0f s elapsed, about %.0f s left   ", what_.c_str(), done, total,
                 100.0 * done / total, s, s * (total - done) / std::max<std::size_t>(done, 1));
    shown_ = true;
  }
  ~Progress() {
    if (shown_) std::fprintf(stderr, "\n");
  }

 private:
  std::string what_;
  std::chrono::steady_clock::time_point start_;
  double last_ = 0;
  bool shown_ = false;
};

void write_wake_vtk(const fs::path& file, const PeriodicWake& w, double t) {
  std::vector<Vec3<double>> pts, normals, chords;
  std::vector<double> gamma, age, wing_index;
  std::vector<std::vector<int>> lines;
  const auto& s = w.settings();
  const int n = 400;
  for (int i = 0; i < w.wings(); ++i) {
    std::vector<int> line;
    for (int k = 0; k <= n; ++k) {
      const double tau = s.near_wake_cutoff + (s.history - s.near_wake_cutoff) * k / n;
      const auto e = w.element(i, t, tau);
      line.push_back(static_cast<int>(pts.size()));
      pts.push_back(e.position);
      normals.push_back(e.normal);
      chords.push_back(e.chord);
      gamma.push_back(e.circulation);
      age.push_back(tau);
      wing_index.push_back(i + 1);
    }
    lines.push_back(line);
  }
  write_vtk_polylines(file, fmt::format("kitewake wake at t = {} s", t), pts, lines,
                      {{"circulation", gamma, {}}, {"age", age, {}}, {"wing", wing_index, {}},
                       {"normal", {}, normals}, {"chord", {}, chords}});
}

// What the orbit's three modes share: the settings, the components and the
// periodic wake of the orbit, computed once by run_simulate.
struct OrbitRun {
  const SimulateSettings& p;
  const fs::path& out;
  kernels::WingProperties wp;
  WingInfo info;
  std::shared_ptr<const ElementWakeModel> wake;
  std::shared_ptr<const ConvectionLaw> conv;
  PeriodicWakeSettings s;
  double period, wind_speed, t_snap;
  const PeriodicWake* w;  // the element wake's, or null with a steady wake
  const std::vector<PeriodicWing>& wings;
  // The induced velocity at a point, at time t, as wing `observer` sees it;
  // with a steady wake only at the wing itself (paper T's model has no field).
  std::function<Vec3<double>(const Vec3<double>&, double, int)> induced;
  std::chrono::steady_clock::time_point t0;
  SimulateResult* result;  // or null
};

// wake_buildup: the wake marched from a vortex-free start beside the periodic
// wake (paper B Fig. 6): buildup.csv, buildup.png.
void write_wake_buildup(const OrbitRun& run, nlohmann::json& summary) {
  const auto& [p, out, wp, info, wake, conv, s, period, wind_speed, t_snap, pw, wings, induced, t0, result] = run;
  const PeriodicWake& w = *pw;
  const int steps = p.steps_per_period;
  const double dt = period / steps;
  const int total = static_cast<int>(std::ceil(p.periods * steps));
  const int every = std::max(1, steps / p.samples);
  WakeMarcher m(read_orbit(p, info), wake, conv, s.wind, s.near_wake_cutoff, dt);
  std::vector<std::string> cols{"t"};
  for (int i = 1; i <= w.wings(); ++i)
    for (const char* c : {"u_x", "u_y", "u_z", "periodic_u_x", "periodic_u_y", "periodic_u_z"})
      cols.push_back(fmt::format("{}_{}", c, i));
  std::vector<std::vector<double>> rows;
  Progress progress("wake build-up");
  double last_period_diff = 0;
  std::optional<WakeSeries> series;
  if (p.vtk_snapshots > 0) series.emplace(out, p.vtk_snapshots, total);
  for (int k = 1; k <= total; ++k) {
    m.step();
    if (series) series->after_step(k, m.wake());
    progress.update(k, total);
    if (k % every != 0) continue;
    const double t = m.time();
    std::vector<double> row{t};
    for (int i = 0; i < w.wings(); ++i) {
      const Vec3<double> q = w.wing(i).trajectory.position(t);
      const Vec3<double> um = m.induced_velocity(q, i), up = w.induced_velocity(q, t, i);
      row.insert(row.end(), {um.x, um.y, um.z, up.x, up.y, up.z});
      if (t > (p.periods - 1) * period) last_period_diff = std::max(last_period_diff, norm(um - up));
    }
    rows.push_back(row);
  }
  summary["steps_per_period"] = steps;
  if (series) summary["vtk_snapshots"] = series->written();
  summary["elements"] = m.elements();
  summary["last_period_max_difference_mps"] = last_period_diff;
  summary["last_period_max_difference_over_wind"] = last_period_diff / wind_speed;
  write_simulate_results(out, "buildup.csv", {cols, rows}, summary, t0, result);
  PlotFigure fig;
  fig.title = "Wake build-up from a vortex-free start (solid) and the periodic wake (dashed)";
  fig.xlabel = "t [s]";
  const char* comp[3] = {"x", "y", "z"};
  for (int c = 0; c < 3; ++c) {
    PlotPanel panel{fmt::format("u_{} / |u_inf|", comp[c]), {}};
    for (int i = 0; i < w.wings(); ++i) {
      PlotSeries a{fmt::format("wing {}, marched", i + 1), {}, {}, "line"}, b{fmt::format("wing {}, periodic", i + 1), {}, {}, "dashed"};
      for (const auto& r : rows) {
        a.x.push_back(r[0]), b.x.push_back(r[0]);
        a.y.push_back(r[1 + 6 * i + c] / wind_speed), b.y.push_back(r[4 + 6 * i + c] / wind_speed);
      }
      panel.series.push_back(a);
      panel.series.push_back(b);
    }
    fig.panels.push_back(panel);
  }
  write_plot_png(out / "buildup.png", fig);
}

// field_map: induction factors on a plane at one instant: field.csv, field.vtk, field.png.
void write_field_map(const OrbitRun& run, nlohmann::json& summary) {
  const auto& [p, out, wp, info, wake, conv, s, period, wind_speed, t_snap, pw, wings, induced, t0, result] = run;
  const PeriodicWake& w = *pw;
  const Vec3<double> o = vec(p.plane_origin), du = vec(p.plane_u), dv = vec(p.plane_v);
  const int nu = p.resolution_u, nv = p.resolution_v;
  std::vector<Vec3<double>> pts, a;
  std::vector<std::vector<double>> rows;
  Progress progress("field map");
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i) {
      const Vec3<double> q = o + du * (double(i) / (nu - 1)) + dv * (double(j) / (nv - 1));
      const Vec3<double> u = w.induced_velocity(q, t_snap, -1) / wind_speed;
      pts.push_back(q);
      a.push_back(u);
      rows.push_back({q.x, q.y, q.z, u.x, u.y, u.z});
      progress.update(pts.size(), static_cast<std::size_t>(nu) * nv);
    }
  std::vector<double> ax, az;
  for (const auto& v : a) ax.push_back(v.x), az.push_back(v.z);
  write_vtk_grid(out / "field.vtk", fmt::format("kitewake induction factors at t = {} s", t_snap), nu, nv, pts,
                 {{"induction", {}, a}, {"a_x", ax, {}}, {"a_z", az, {}}});
  write_simulate_results(out, "field.csv", {{"x", "y", "z", "a_x", "a_y", "a_z"}, rows}, summary, t0, result);
  PlotFigure fig;
  fig.title = fmt::format("Induction factors at t = {} s", t_snap);
  fig.xlabel = "along plane_u [m]";
  fig.ylabel = "along plane_v [m]";
  fig.images = {{nu, nv, ax, 0, norm(du), 0, norm(dv), "a_x = u_x / |u_inf|"},
                {nu, nv, az, 0, norm(du), 0, norm(dv), "a_z = u_z / |u_inf|"}};
  write_plot_png(out / "field.png", fig);
}

// periodic_orbit: induced velocities at the wings and pitot probes and the
// loads over one period: timeseries.csv, wake.vtk, induced_velocity.png, loads.png.
void write_periodic_orbit(const OrbitRun& run, nlohmann::json& summary) {
  const auto& [p, out, wp, info, wake, conv, s, period, wind_speed, t_snap, pw, wings, induced, t0, result] = run;
  const int n = p.samples;
  const double lp = p.pitot_length * wp.span(), rho = p.air_density;
  std::vector<std::string> cols{"t"};
  for (int i = 1; i <= static_cast<int>(wings.size()); ++i)
    for (const char* c : {"u_x", "u_y", "u_z", "pitot_u_x", "pitot_u_y", "pitot_u_z", "F_x", "F_y", "F_z", "airspeed"})
      cols.push_back(fmt::format("{}_{}", c, i));
  std::vector<std::vector<double>> rows;
  Progress progress("periodic orbit");
  for (int k = 0; k < n; ++k) {
    const double t = period * k / n;
    std::vector<double> row{t};
    for (int i = 0; i < static_cast<int>(wings.size()); ++i) {
      const auto& tr = wings[i].trajectory;
      const Vec3<double> q = tr.position(t);
      const Vec3<double> u = induced(q, t, i);
      // Pitot probe l_p ahead of the wing along the chord (Eq. 34): the body's
      // forward chord axis is against the kinematic apparent wind.
      const Vec3<double> ua0 = s.wind - tr.velocity(t);
      const Vec3<double> up = induced(q - ua0 * (lp / norm(ua0)), t, i);
      const Vec3<double> r = q - tr.anchor(t);
      const auto aero = kernels::wing_aerodynamics(wp, rho, s.wind, u, tr.velocity(t), r / norm(r),
                                                   tr.lift_coefficient(t), tr.roll(t));
      row.insert(row.end(), {u.x, u.y, u.z, up.x, up.y, up.z, aero.force.x, aero.force.y, aero.force.z,
                             norm(aero.apparent_wind)});
    }
    rows.push_back(row);
    progress.update(k + 1, n);
  }
  if (pw) write_wake_vtk(out / "wake.vtk", *pw, t_snap);  // a steady wake has no elements
  const std::size_t per = 10;
  for (int i = 0; i < static_cast<int>(wings.size()); ++i) {
    nlohmann::json wing;
    for (int c = 0; c < 10; ++c) {
      double mean = 0;
      for (const auto& r : rows) mean += r[1 + per * i + c];
      wing["mean_" + cols[1 + per * i + c].substr(0, cols[1 + per * i + c].size() - 2)] = mean / rows.size();
    }
    summary["wing" + std::to_string(i + 1)] = wing;
  }
  write_simulate_results(out, "timeseries.csv", {cols, rows}, summary, t0, result);

  auto column = [&](std::size_t c) {
    std::vector<double> v;
    for (const auto& r : rows) v.push_back(r[c]);
    return v;
  };
  auto scaled = [&](std::size_t c, double f) {
    auto v = column(c);
    for (auto& x : v) x *= f;
    return v;
  };
  PlotFigure iv, ld;
  iv.title = "Induced velocity over one period (periodic wake)";
  iv.xlabel = ld.xlabel = "t [s]";
  ld.title = "Aerodynamic loads over one period";
  const char* comp[3] = {"x", "y", "z"};
  for (int c = 0; c < 3; ++c) {
    PlotPanel a{fmt::format("u_{} / |u_inf|", comp[c]), {}}, f{fmt::format("F_{} [kN]", comp[c]), {}};
    for (int i = 0; i < static_cast<int>(wings.size()); ++i) {
      a.series.push_back({fmt::format("wing {} at the wing", i + 1), column(0), scaled(1 + per * i + c, 1 / wind_speed), "line"});
      a.series.push_back({fmt::format("wing {} at the pitot probe", i + 1), column(0), scaled(4 + per * i + c, 1 / wind_speed), "dashed"});
      f.series.push_back({fmt::format("wing {}", i + 1), column(0), scaled(7 + per * i + c, 1e-3), "line"});
    }
    iv.panels.push_back(a);
    ld.panels.push_back(f);
  }
  write_plot_pngs({{out / "induced_velocity.png", iv}, {out / "loads.png", ld}});
}

}  // namespace

// marching.cpp; `keys` gives the settings' file locations.
void run_time_marching(const Scenario& sc, const SimulateSettings& p, const Parameters& keys, const fs::path& out,
                       Stage stage, SimulateResult* result);

void run_simulate(const Scenario& sc, const fs::path& out, Stage stage, SimulateResult* result) {
  const auto& section = sc.root.get_component("simulate");
  if (!section.parameters) throw InputError(sc.file.string() + ": no 'simulate:' section");
  const SimulateSettings p = simulate_binding().read(*section.parameters);
  if (!p.orbit_mode()) return run_time_marching(sc, p, *section.parameters, out, stage, result);
  // The mode's keys and components are required by the spec (simulate_spec, simulate_scenario_rules).

  kernels::WingProperties wp;
  wp.area = p.wing_area;
  wp.aspect_ratio = p.aspect_ratio;
  wp.span_efficiency = p.span_efficiency;
  wp.cd0 = p.cd0;
  const WingInfo info{"wing", wp.span(), wp.aspect_ratio, wp.span_efficiency};
  // periodic_orbit takes a wake of either face; the other modes need elements.
  const bool either = p.mode == "periodic_orbit";
  const auto any_wake = create_wake(sc, either ? std::vector<WakeFace>{WakeFace::element, WakeFace::steady}
                                               : std::vector<WakeFace>{WakeFace::element},
                                    "simulate mode " + p.mode);
  const auto wake = std::dynamic_pointer_cast<const ElementWakeModel>(any_wake);
  const auto steady = std::dynamic_pointer_cast<const SteadyWakeModel>(any_wake);
  const auto conv = create_convection(sc, *any_wake);
  const double period = p.period;
  PeriodicWakeSettings s;
  s.wind = vec(p.wind);
  s.near_wake_cutoff = p.near_wake_cutoff;
  s.history = p.periods * period;
  s.quadrature.abs_tol = p.tolerance;
  s.quadrature.rel_tol = 1e-9;
  s.fixed_point_tolerance = 10 * p.tolerance;
  const std::vector<PeriodicWing> wings = read_orbit(p, info);
  if (steady && wings.size() != 1)
    throw InputError(located_key(sc, *section.parameters, "wings") +
                     ": a steady wake model (paper T) describes one wing on its loop; use an element wake for two");
  if (stage == Stage::check) return;
  const auto t0 = std::chrono::steady_clock::now();
  const double wind_speed = norm(s.wind);
  const double t_snap = p.time;
  nlohmann::json summary;
  summary["mode"] = p.mode;
  summary["wings"] = wings.size();
  summary["period_s"] = period;
  summary["wake"] = sc.root.get_component("wake").type;
  std::unique_ptr<PeriodicWake> w;
  std::unique_ptr<SteadyOrbitWake> sw;
  std::function<Vec3<double>(const Vec3<double>&, double, int)> induced;
  if (steady) {
    // The loop's operating point from the samples (kernels/steady_orbit.hpp);
    // the far wake's velocity at the wing, also used at the pitot probe
    // (the model gives no field around the wing).
    sw = std::make_unique<SteadyOrbitWake>(wings[0], *steady, s.wind, std::max(p.samples, 64));
    induced = [&sw](const Vec3<double>&, double t, int) { return sw->induced_velocity(t); };
    const auto& op = sw->operating_point();
    const auto& in = sw->induction();
    summary["steady_wake"] = {{"kappa0", op.inverse_turning_ratio},
                              {"radius_m", sw->averages().radius},
                              {"mean_CL", op.lift_coefficient},
                              {"wing_speed_ratio", op.wing_speed_ratio},
                              {"wind_along_axis_mps", sw->averages().wind_along_axis},
                              {"axial_induction", in.axial_induction},
                              {"near_axial_induction", in.near_axial_induction},
                              {"far_axial_induction", in.axial_induction - in.near_axial_induction},
                              {"radial_induction", in.radial_induction},
                              {"torsional_parameter", in.torsional_parameter}};
  } else {
    w = std::make_unique<PeriodicWake>(wings, wake, conv, s);
    induced = [&w](const Vec3<double>& q, double t, int i) { return w->induced_velocity(q, t, i); };
    summary["history_s"] = s.history;
    summary["fixed_point_iterations"] = w->fixed_point_iterations();
    summary["convection"] = sc.root.get_component("convection").type;
  }

  const OrbitRun run{p, out, wp, info, wake, conv, s, period, wind_speed, t_snap, w.get(), wings, induced, t0, result};
  const std::string& mode = p.mode;
  if (mode == "wake_buildup") write_wake_buildup(run, summary);
  else if (mode == "field_map") write_field_map(run, summary);
  else write_periodic_orbit(run, summary);
}

}  // namespace kitewake
