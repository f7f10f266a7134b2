#include "kitewake/commands/simulate.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "kitewake/core/atomic_file.hpp"
#include "kitewake/core/error.hpp"
#include "kitewake/io/csv.hpp"
#include "kitewake/io/plot.hpp"
#include "kitewake/io/vtk.hpp"
#include "kitewake/kernels/wing_aerodynamics.hpp"
#include "kitewake/sim/periodic_wake.hpp"
#include "kitewake/sim/wake_marcher.hpp"

namespace fs = std::filesystem;

namespace kitewake {

ParameterSpec simulate_spec() {
  ParameterSpec s("Settings of `kitewake simulate`: wings on a prescribed periodic orbit and their wake.");
  s.enumeration("mode", {"periodic_orbit", "field_map", "wake_buildup", "time_marching"}, "periodic_orbit",
                "periodic_orbit: induced velocities and loads over one period of the periodic wake; field_map: "
                "induction factors on a plane at one instant; wake_buildup: the wake marched from a vortex-free "
                "start over `periods` periods, beside the periodic wake (paper B Fig. 6); time_marching: the "
                "scenario's dynamics integrated in time (Radau IIA) with controls from a time series, coupled with "
                "the wake it sheds when wake and convection are given.");
  const std::vector<std::string> periodic{"periodic_orbit", "field_map", "wake_buildup"};
  s.real("duration", 0, "s", "time_marching: simulated time.").at_least(0).required_when("mode", {"time_marching"});
  s.real("output_interval", 0.05, "s", "time_marching: interval of the rows of timeseries.csv.").above(0);
  s.string("controls", "", "time_marching: CSV with t and the model's control names (default: all zero).")
      .relative_to_file();
  s.enumeration("controls_interpolation", {"linear", "hold"}, "linear",
                "time_marching: between the samples of `controls`, linear, or hold (each sample's value until the "
                "next, as the optimizer's piecewise-constant controls in controls.csv).");
  s.real("controls_period", 0, "s",
         "time_marching: repeat the controls table with this period (0: hold its last row after its end).")
      .at_least(0);
  s.options("initial_state", "time_marching: initial values of states and parameters by name (others: the "
                              "model's nominal values), e.g. {q.x: 300, l: 400}.");
  s.real("rtol", 1e-6, "1", "time_marching: relative tolerance of the integrator.").above(0);
  s.real("atol", 1e-6, "1", "time_marching: absolute tolerance of the integrator.").above(0);
  s.real("max_step", 0.05, "s", "time_marching: largest integrator step.").above(0);
  s.real("wake_step", 0.02, "s",
         "time_marching with a wake: each wing sheds one element per wake step (from its state at the step's "
         "midpoint); the induced velocity at the wings is updated every half step.")
      .above(0);
  s.boolean("induction_in_shedding", false,
            "time_marching: shed with the apparent wind including the induced velocity (default: the kinematic "
            "one, as the periodic wake and the optimizer).");
  s.integer("steps_per_period", 200, "wake_buildup: time steps per period (one element shed per wing and step).")
      .at_least(8);
  s.string("trajectory", "", "CSV of one period of the orbit (header: see `kitewake simulate --help`), relative to this file.")
      .relative_to_file()
      .required_when("mode", periodic);
  s.integer("wings", 1, "Number of wings in the trajectory file (1 or 2).").at_least(1).at_most(2);
  s.enumeration("anchor", {"fixed", "moving"}, "fixed",
                "The point e_r points away from (Eq. 13): `tether_anchor` (fixed) or the columns xa,ya,za (moving).");
  s.real_vector("tether_anchor", {0, 0, 0}, "m", "Fixed tether anchor (anchor: fixed).").of_size(3);
  s.real("period", 0, "s", "The orbit's period.").at_least(0).required_when("mode", periodic);
  s.real_vector("wind", {0, 0, 0}, "m/s", "Uniform free-stream wind u_inf.").of_size(3).required_when("mode", periodic);
  s.real("wing_area", 200, "m^2", "Wing area S (loads).").above(0);
  s.real("aspect_ratio", 10, "1", "Wing aspect ratio AR; the span is sqrt(S AR).").above(0);
  s.real("span_efficiency", 0.749, "1", "Span efficiency e (Eq. 29-30).").above(0).at_most(1);
  s.real("cd0", 0.008, "1", "Parasitic drag coefficient C_D0 (loads).").at_least(0);
  s.real("air_density", 1.225, "kg/m^3", "Air density rho.").above(0);
  s.real("near_wake_cutoff", 0, "s",
         "T of Eq. 19: each wing ignores its own wake younger than this (> 0; with time_marching, when the wake is "
         "coupled).")
      .at_least(0)
      .required_when("mode", periodic);
  s.real("periods", 6.5, "1", "Wake history in periods (paper B Sect. 4.2 uses 6.5).").above(0);
  s.real("pitot_length", 0.9, "1", "Pitot probe length l_p in spans, ahead of the wing along the chord (Eq. 34).")
      .at_least(0);
  s.integer("samples", 64, "Output instants per period (periodic_orbit).").at_least(4);
  s.real("time", 0, "s", "Instant of the wake geometry (wake.vtk) and of the field map.");
  s.real("tolerance", 1e-5, "m/s", "Absolute tolerance of the wake quadrature.").above(0);
  s.real_vector("plane_origin", {0, 0, 0}, "m", "field_map: a corner of the plane.").of_size(3);
  s.real_vector("plane_u", {0, 1, 0}, "m", "field_map: the plane's first edge (direction and length).").of_size(3);
  s.real_vector("plane_v", {0, 0, 1}, "m", "field_map: the plane's second edge.").of_size(3);
  s.integer("resolution_u", 41, "field_map: grid points along plane_u.").at_least(2);
  s.integer("resolution_v", 41, "field_map: grid points along plane_v.").at_least(2);
  // The orbit's modes need a positive period and cut-off (the own wake at the
  // wing is singular at tau = 0).
  for (const char* key : {"period", "near_wake_cutoff"})
    s.rule({key}, [key = std::string(key)](const Parameters& p) -> std::optional<std::string> {
      if (p.get_string("mode") != "time_marching" && p.given(key) && !(p.get_real(key) > 0))
        return std::string("must be positive") + (key == "near_wake_cutoff" ? " (the own wake at the wing is singular at tau = 0)" : "");
      return std::nullopt;
    });
  return s;
}

void simulate_scenario_rules(ParameterSpec& scenario) {
  for (const char* slot : {"wake", "convection"})
    scenario.rule({"simulate"}, [slot = std::string(slot)](const Parameters& root) -> std::optional<std::string> {
      const auto& section = root.get_component("simulate");
      if (!section.parameters) return std::nullopt;
      const std::string& mode = section.parameters->get_string("mode");
      const ComponentConfig& c = root.get_component(slot);
      if (mode == "time_marching" || !c.type.empty()) return std::nullopt;
      return slot + ": required in mode " + mode +
             (slot == "wake" ? " (e.g. {type: hybrid})" : " (free, far or near)");
    });
}

namespace {

Vec3<double> vec(const std::vector<double>& v) { return {v[0], v[1], v[2]}; }

std::vector<PeriodicWing> read_orbit(const Parameters& p, const WingInfo& info) {
  const int n = static_cast<int>(p.get_int("wings"));
  const bool moving = p.get_string("anchor") == "moving";
  std::vector<std::string> cols{"t"};
  for (int i = 1; i <= n; ++i)
    for (const char* c : {"x", "y", "z", "CL", "psi"}) cols.push_back(fmt::format("{}{}", c, i));
  if (moving) cols.insert(cols.end(), {"xa", "ya", "za"});
  const fs::path file = p.get_string("trajectory");
  const CsvTable t = CsvTable::read(file, cols);
  const double period = p.get_real("period");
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
      w.trajectory.set_anchor(vec(p.get_real_vector("tether_anchor")));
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
  const Parameters& p;
  const fs::path& out;
  kernels::WingProperties wp;
  WingInfo info;
  std::shared_ptr<ElementWakeModel> wake;
  std::shared_ptr<ConvectionLaw> conv;
  PeriodicWakeSettings s;
  double period, wind_speed, t_snap;
  const PeriodicWake& w;
  std::chrono::steady_clock::time_point t0;
};

// wake_buildup: the wake marched from a vortex-free start beside the periodic
// wake (paper B Fig. 6): buildup.csv, buildup.png.
void write_wake_buildup(const OrbitRun& run, nlohmann::json& summary) {
  const auto& [p, out, wp, info, wake, conv, s, period, wind_speed, t_snap, w, t0] = run;
  const int steps = static_cast<int>(p.get_int("steps_per_period"));
  const double dt = period / steps;
  const int total = static_cast<int>(std::ceil(p.get_real("periods") * steps));
  const int every = std::max(1, steps / static_cast<int>(p.get_int("samples")));
  WakeMarcher m(read_orbit(p, info), wake, conv, s.wind, s.near_wake_cutoff, dt);
  std::vector<std::string> cols{"t"};
  for (int i = 1; i <= w.wings(); ++i)
    for (const char* c : {"u_x", "u_y", "u_z", "periodic_u_x", "periodic_u_y", "periodic_u_z"})
      cols.push_back(fmt::format("{}_{}", c, i));
  std::vector<std::vector<double>> rows;
  Progress progress("wake build-up");
  double last_period_diff = 0;
  for (int k = 1; k <= total; ++k) {
    m.step();
    progress.update(k, total);
    if (k % every != 0) continue;
    const double t = m.time();
    std::vector<double> row{t};
    for (int i = 0; i < w.wings(); ++i) {
      const Vec3<double> q = w.wing(i).trajectory.position(t);
      const Vec3<double> um = m.induced_velocity(q, i), up = w.induced_velocity(q, t, i);
      row.insert(row.end(), {um.x, um.y, um.z, up.x, up.y, up.z});
      if (t > (p.get_real("periods") - 1) * period) last_period_diff = std::max(last_period_diff, norm(um - up));
    }
    rows.push_back(row);
  }
  write_csv(out / "buildup.csv", cols, rows);
  summary["steps_per_period"] = steps;
  summary["elements"] = m.elements();
  summary["last_period_max_difference_mps"] = last_period_diff;
  summary["last_period_max_difference_over_wind"] = last_period_diff / wind_speed;
  summary["cpu_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  write_file_atomically(out / "summary.json", summary.dump(2) + "\n");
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
  const auto& [p, out, wp, info, wake, conv, s, period, wind_speed, t_snap, w, t0] = run;
  const Vec3<double> o = vec(p.get_real_vector("plane_origin")), du = vec(p.get_real_vector("plane_u")),
                     dv = vec(p.get_real_vector("plane_v"));
  const int nu = static_cast<int>(p.get_int("resolution_u")), nv = static_cast<int>(p.get_int("resolution_v"));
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
  write_csv(out / "field.csv", {"x", "y", "z", "a_x", "a_y", "a_z"}, rows);
  std::vector<double> ax, az;
  for (const auto& v : a) ax.push_back(v.x), az.push_back(v.z);
  write_vtk_grid(out / "field.vtk", fmt::format("kitewake induction factors at t = {} s", t_snap), nu, nv, pts,
                 {{"induction", {}, a}, {"a_x", ax, {}}, {"a_z", az, {}}});
  summary["cpu_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  write_file_atomically(out / "summary.json", summary.dump(2) + "\n");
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
  const auto& [p, out, wp, info, wake, conv, s, period, wind_speed, t_snap, w, t0] = run;
  const int n = static_cast<int>(p.get_int("samples"));
  const double lp = p.get_real("pitot_length") * wp.span(), rho = p.get_real("air_density");
  std::vector<std::string> cols{"t"};
  for (int i = 1; i <= w.wings(); ++i)
    for (const char* c : {"u_x", "u_y", "u_z", "pitot_u_x", "pitot_u_y", "pitot_u_z", "F_x", "F_y", "F_z", "airspeed"})
      cols.push_back(fmt::format("{}_{}", c, i));
  std::vector<std::vector<double>> rows;
  Progress progress("periodic orbit");
  for (int k = 0; k < n; ++k) {
    const double t = period * k / n;
    std::vector<double> row{t};
    for (int i = 0; i < w.wings(); ++i) {
      const auto& tr = w.wing(i).trajectory;
      const Vec3<double> q = tr.position(t);
      const Vec3<double> u = w.induced_velocity(q, t, i);
      // Pitot probe l_p ahead of the wing along the chord (Eq. 34): the body's
      // forward chord axis is against the kinematic apparent wind.
      const Vec3<double> ua0 = s.wind - tr.velocity(t);
      const Vec3<double> up = w.induced_velocity(q - ua0 * (lp / norm(ua0)), t, i);
      const Vec3<double> r = q - tr.anchor(t);
      const auto aero = kernels::wing_aerodynamics(wp, rho, s.wind, u, tr.velocity(t), r / norm(r),
                                                   tr.lift_coefficient(t), tr.roll(t));
      row.insert(row.end(), {u.x, u.y, u.z, up.x, up.y, up.z, aero.force.x, aero.force.y, aero.force.z,
                             norm(aero.apparent_wind)});
    }
    rows.push_back(row);
    progress.update(k + 1, n);
  }
  write_csv(out / "timeseries.csv", cols, rows);
  write_wake_vtk(out / "wake.vtk", w, t_snap);
  const std::size_t per = 10;
  for (int i = 0; i < w.wings(); ++i) {
    nlohmann::json wing;
    for (int c = 0; c < 10; ++c) {
      double mean = 0;
      for (const auto& r : rows) mean += r[1 + per * i + c];
      wing["mean_" + cols[1 + per * i + c].substr(0, cols[1 + per * i + c].size() - 2)] = mean / rows.size();
    }
    summary["wing" + std::to_string(i + 1)] = wing;
  }
  summary["cpu_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  write_file_atomically(out / "summary.json", summary.dump(2) + "\n");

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
    for (int i = 0; i < w.wings(); ++i) {
      a.series.push_back({fmt::format("wing {} at the wing", i + 1), column(0), scaled(1 + per * i + c, 1 / wind_speed), "line"});
      a.series.push_back({fmt::format("wing {} at the pitot probe", i + 1), column(0), scaled(4 + per * i + c, 1 / wind_speed), "dashed"});
      f.series.push_back({fmt::format("wing {}", i + 1), column(0), scaled(7 + per * i + c, 1e-3), "line"});
    }
    iv.panels.push_back(a);
    ld.panels.push_back(f);
  }
  write_plot_png(out / "induced_velocity.png", iv);
  write_plot_png(out / "loads.png", ld);
}

}  // namespace

void run_time_marching(const Scenario& sc, const Parameters& p, const fs::path& out, Stage stage);  // simulate_marching.cpp

void run_simulate(const Scenario& sc, const fs::path& out, Stage stage) {
  const auto& section = sc.root.get_component("simulate");
  if (!section.parameters) throw InputError(sc.file.string() + ": no 'simulate:' section");
  const Parameters& p = *section.parameters;
  if (p.get_string("mode") == "time_marching") return run_time_marching(sc, p, out, stage);
  // The mode's keys and components are required by the spec (simulate_spec, simulate_scenario_rules).

  kernels::WingProperties wp;
  wp.area = p.get_real("wing_area");
  wp.aspect_ratio = p.get_real("aspect_ratio");
  wp.span_efficiency = p.get_real("span_efficiency");
  wp.cd0 = p.get_real("cd0");
  const WingInfo info{"wing", wp.span(), wp.aspect_ratio, wp.span_efficiency};
  auto wake = sc.registry->create_as<ElementWakeModel>(sc.root.get_component("wake"), ComponentKind::wake,
                                                        "element wake (vortex loops or dipoles)");
  auto conv = sc.registry->create_as<ConvectionLaw>(sc.root.get_component("convection"), ComponentKind::convection,
                                                    "convection law");
  const double period = p.get_real("period");
  PeriodicWakeSettings s;
  s.wind = vec(p.get_real_vector("wind"));
  s.near_wake_cutoff = p.get_real("near_wake_cutoff");
  s.history = p.get_real("periods") * period;
  s.quadrature.abs_tol = p.get_real("tolerance");
  s.quadrature.rel_tol = 1e-9;
  s.fixed_point_tolerance = 10 * p.get_real("tolerance");
  if (stage == Stage::check) {
    read_orbit(p, info);
    return;
  }
  const auto t0 = std::chrono::steady_clock::now();
  const PeriodicWake w(read_orbit(p, info), wake, conv, s);
  const double wind_speed = norm(s.wind);
  const double t_snap = p.get_real("time");
  nlohmann::json summary;
  summary["mode"] = p.get_string("mode");
  summary["wings"] = w.wings();
  summary["period_s"] = period;
  summary["history_s"] = s.history;
  summary["fixed_point_iterations"] = w.fixed_point_iterations();
  summary["wake"] = sc.root.get_component("wake").type;
  summary["convection"] = sc.root.get_component("convection").type;

  const OrbitRun run{p, out, wp, info, wake, conv, s, period, wind_speed, t_snap, w, t0};
  const std::string& mode = p.get_string("mode");
  if (mode == "wake_buildup") write_wake_buildup(run, summary);
  else if (mode == "field_map") write_field_map(run, summary);
  else write_periodic_orbit(run, summary);
}

}  // namespace kitewake
