// kitewake simulate against closed forms.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>

#include <fmt/format.h>

#include "kitewake/commands/command_table.hpp"
#include "kitewake/commands/probe.hpp"
#include "kitewake/commands/simulate.hpp"
#include "kitewake/io/csv.hpp"
#include "kitewake/config/yaml_config.hpp"
#include "kitewake/kernels/vortex_loop.hpp"
#include "kitewake/plugin/registry.hpp"
#include "kitewake/sim/wake_marcher.hpp"
#include "kitewake/sim/periodic_wake.hpp"
#include "components.hpp"
#include "test_files.hpp"
#include "test_paths.hpp"

using namespace kitewake;
using V = Vec3<double>;
constexpr double pi = std::numbers::pi;

namespace {
using test_files::dir;
using test_files::write;
}  // namespace

TEST(Simulate, StillWingInducedVelocityAndLoadsMatchTheClosedForms) {
  // A wing held still in a uniform wind with free convection: its own wake
  // from T to the history is the rectangle |u| T .. |u| H behind it (the
  // near-wake cut leaves the front filament there), and the loads are lift and
  // drag (paper B Eq. 10-14) with u_a = u_inf + w.
  const double U = 12, S = 200, AR = 10, e = 0.8, cl = 0.9, T = 0.5, periods = 5, P = 4, rho = 1.225;
  write("still2.csv", "t,x1,y1,z1,CL1,psi1\n0,0,0,150,0.9,0\n1,0,0,150,0.9,0\n2,0,0,150,0.9,0\n3,0,0,150,0.9,0\n");
  const auto yaml = write("still2.yaml", fmt::format("wake: vortex_loop\nconvection: free\nsimulate:\n  trajectory: still2.csv\n"
                                                     "  period: {}\n  wind: [{}, 0, 0]\n  tether_anchor: [-300, 0, -300]\n"
                                                     "  wing_area: {}\n  aspect_ratio: {}\n  span_efficiency: {}\n  cd0: 0.01\n"
                                                     "  near_wake_cutoff: {}\n  periods: {}\n  samples: 4\n  tolerance: 1.0e-9\n",
                                                     P, U, S, AR, e, T, periods));
  const std::string out = dir() + "still_out";
  run_simulate(load_scenario(yaml), out);
  const auto t = CsvTable::read(out + "/timeseries.csv",
                                {"t", "u_x_1", "u_y_1", "u_z_1", "pitot_u_x_1", "pitot_u_y_1", "pitot_u_z_1", "F_x_1",
                                 "F_y_1", "F_z_1", "airspeed_1"});
  const double b = std::sqrt(S * AR), H = periods * P;
  const double gamma = 2 * b / (pi * AR * e) * cl * U;
  const WakeElement<double> rect{{U * (T + H) / 2, 0, 150}, gamma, {0, 0, 1}, {1, 0, 0}, pi / 4 * b};
  const V w = kernels::rectangular_loop_velocity(V{0, 0, 150}, rect, U * (H - T));
  const V wp = kernels::rectangular_loop_velocity(V{-0.9 * b, 0, 150}, rect, U * (H - T));
  ASSERT_EQ(t.rows(), 4u);
  for (std::size_t r = 0; r < t.rows(); ++r) {
    EXPECT_NEAR(t.number(r, "u_x_1"), w.x, 1e-7);
    EXPECT_NEAR(t.number(r, "u_z_1"), w.z, 1e-7);
    EXPECT_NEAR(t.number(r, "pitot_u_z_1"), wp.z, 1e-7);
    // Loads with u_a = (U + w_x, 0, w_z): lift normal to u_a in the x-z plane, drag along it.
    const V ua{U + w.x, w.y, w.z};
    const double q = 0.5 * rho * S * norm(ua), cd = 0.01 + cl * cl / (pi * AR * e);
    const V el = V{-ua.z, 0, ua.x} / norm(ua);
    const V F = el * (q * cl * norm(ua)) + ua * (q * cd);
    EXPECT_NEAR(t.number(r, "F_x_1"), F.x, 1e-6 * norm(F));
    EXPECT_NEAR(t.number(r, "F_z_1"), F.z, 1e-6 * norm(F));
    EXPECT_NEAR(t.number(r, "airspeed_1"), norm(ua), 1e-9);
  }
}

namespace {
// One wing on the circular orbit of models/examples/circle_trajectory.csv.
PeriodicWing circle_wing() {
  const double R = 50, v = 30, P = 2 * pi * R / v;
  std::vector<double> t, cl, psi;
  std::vector<V> q;
  for (int i = 0; i < 48; ++i) {
    const double a = 2 * pi * i / 48;
    t.push_back(P * i / 48), q.push_back({0, R * std::cos(a), 200 + R * std::sin(a)}), cl.push_back(1), psi.push_back(0);
  }
  PeriodicWing w{PrescribedTrajectory(t, q, cl, psi, P), WingInfo{"wing", 44.72, 10, 0.75}};
  w.trajectory.set_anchor(V{-400, 0, 0});
  return w;
}

struct Components {
  kitewake::testing::YamlComponents y;
  std::shared_ptr<ElementWakeModel> wake;
  std::shared_ptr<ConvectionLaw> conv;
  explicit Components(const std::string& yaml)
      : y(yaml), wake(y.make<ElementWakeModel>("wake", ComponentKind::wake)),
        conv(y.make<ConvectionLaw>("convection", ComponentKind::convection)) {}
};

// Periodic-wake settings for the circle: wind 12 m/s along x, N periods of
// history, the near-wake cutoff 8 steps of a 96-step period.
PeriodicWakeSettings circle_settings(double periods, double period, double abs_tol) {
  PeriodicWakeSettings s;
  s.wind = {12, 0, 0};
  s.near_wake_cutoff = 8 * period / 96;
  s.history = periods * period;
  s.quadrature.abs_tol = abs_tol;
  s.quadrature.rel_tol = 1e-12;
  return s;
}
}  // namespace

namespace {
// The wake marched from a vortex-free start against the periodic wake with
// N = 3 periods of history, at the wing after 3 periods: at 96 and 192
// steps a period.
std::pair<double, double> marched_against_periodic(const std::string& yaml) {
  Components c(yaml);
  const PeriodicWing wing = circle_wing();
  const double P = wing.trajectory.period(), N = 3;
  const PeriodicWakeSettings s = circle_settings(N, P, 1e-10);
  const double cutoff = s.near_wake_cutoff;
  const PeriodicWake periodic({wing}, c.wake, c.conv, s);
  auto difference = [&](int steps) {
    WakeMarcher m({wing}, c.wake, c.conv, s.wind, cutoff, P / steps);
    for (int k = 0; k < N * steps; ++k) m.step();
    const V q = wing.trajectory.position(m.time());
    return norm(m.induced_velocity(q, 0) - periodic.induced_velocity(q, m.time(), 0));
  };
  return {difference(96), difference(192)};
}
}  // namespace

TEST(WakeBuildup, MarchedWakeConvergesToThePeriodicWakeWithSecondOrder) {
  // After N periods the wake marched from a vortex-free start holds exactly
  // the ages [0, N P] of the periodic wake with N periods of history; with
  // free convection the two differ only by the midpoint rule in the age, so
  // the difference falls as dt^2 (the near-wake cutoff is a whole number of
  // steps at both resolutions).
  const auto [e1, e2] = marched_against_periodic("wake: vortex_loop\nconvection: free\n");
  std::printf("marched vs periodic at the wing: %.3e m/s (96 steps), %.3e m/s (192 steps)\n", e1, e2);
  EXPECT_NEAR(e1 / e2, 4.0, 0.4);
  EXPECT_LT(e2, 4e-4);  // we measured 1.7e-4 m/s
}

// The same with cores that grow with age: the marcher ages each element as
// it moves it, the periodic wake by its quadrature's tau (independent code);
// an age that lagged a step would be first order.
TEST(WakeBuildup, MarchedWakeWithGrowingCoresConvergesToThePeriodicWakeWithSecondOrder) {
  const auto [e1, e2] = marched_against_periodic(
      "wake: {type: vortex_loop, core_radius: 2, core_growth_viscosity: 4}\nconvection: free\n");
  std::printf("growing cores, marched vs periodic at the wing: %.3e m/s (96 steps), %.3e m/s (192 steps)\n", e1, e2);
  EXPECT_NEAR(e1 / e2, 4.0, 0.4);
  EXPECT_LT(e2, 4e-4);
}

TEST(WakeBuildup, FarConvectionSettlesNearThePeriodicFixedPoint) {
  // With `far` convection the early elements move with the induction of a
  // wake not yet built; after 6 periods the marched induced velocity at the
  // wing is within the tolerance we measured of the periodic fixed point.
  Components c("wake: vortex_loop\nconvection: far\n");
  const PeriodicWing wing = circle_wing();
  const double P = wing.trajectory.period(), N = 6;
  const PeriodicWakeSettings s = circle_settings(N, P, 1e-8);
  const double cutoff = s.near_wake_cutoff;
  const PeriodicWake periodic({wing}, c.wake, c.conv, s);
  WakeMarcher m({wing}, c.wake, c.conv, s.wind, cutoff, P / 96);
  for (int k = 0; k < N * 96; ++k) m.step();
  const V q = wing.trajectory.position(m.time());
  const V um = m.induced_velocity(q, 0), up = periodic.induced_velocity(q, m.time(), 0);
  std::printf("far convection after 6 periods: %.3e m/s of %.3e m/s\n", norm(um - up), norm(up));
  EXPECT_LT(norm(um - up), 0.01 * norm(up));
}

TEST(TimeMarching, KiteAtRestConvergesToThePeriodicWakeOfItsOrbitWithSecondOrder) {
  // simulate's time_marching: the single kite's DAE integrated with the wake
  // it sheds from a vortex-free start (vortex loops, `far` convection). With
  // much drag it settles at rest in the wind within about 30 s, at the
  // equilibrium its own wake shifts a little: a periodic orbit of any period.
  // Two checks of the marched induced velocity at the wing after 40 s:
  // (1) self-convergence at second order in the wake step (midpoint rule in
  // the wake age; 0.04 s does not divide the 0.5 s near-wake cutoff, so the
  // partial element at the cutoff is exercised), (2) its Richardson limit
  // against the periodic wake of mode periodic_orbit (PeriodicWake, adaptive
  // quadrature of Eq. 18-19) on that orbit with the same 40 s of history.
  // The remaining gap (we measured 5e-5 of the value) is the memory of the
  // kite's settling: its early wake lies elsewhere than a still wing's.
  const double l = 100, el = 42 * pi / 180, duration = 40, cutoff = 0.5;
  auto march = [&](double wake_step) {
    const std::string name = fmt::format("marching_rest_{}", wake_step);
    const auto yaml = write(name + ".yaml",
                            fmt::format("dynamics: {{type: single_kite, wind_speed: 10, cd0: 0.3}}\n"
                                        "wake: {{type: vortex_loop, near_wake_time: {0}, core_radius: 1.4}}\n"
                                        "convection: far\n"
                                        "simulate:\n  mode: time_marching\n  duration: {1}\n  output_interval: 0.5\n"
                                        "  near_wake_cutoff: {0}\n  wake_step: {2}\n  rtol: 1.0e-8\n  atol: 1.0e-8\n"
                                        "  initial_state: {{q.x: {3}, q.y: 0, q.z: {4}, dq.x: 0, dq.y: 0, dq.z: 0, "
                                        "CL: 0.6, psi: 0, l: {5}}}\n",
                                        cutoff, duration, wake_step, l * std::cos(el), l * std::sin(el), l));
    run_simulate(load_scenario(yaml), dir() + name);
    return CsvTable::read(dir() + name + "/timeseries.csv",
                          {"t", "q.x", "q.y", "q.z", "dq.x", "dq.y", "dq.z", "CL", "psi", "lambda", "tether_force", "airspeed",
                           "reel_out_power", "length_error", "induced_x_1", "induced_y_1", "induced_z_1"});
  };
  const CsvTable coarse = march(0.04), medium = march(0.02), fine = march(0.01);
  const std::size_t last = fine.rows() - 1;
  ASSERT_NEAR(fine.number(last, "t"), duration, 1e-9);
  EXPECT_LT(std::hypot(fine.number(last, "dq.x"), fine.number(last, "dq.z")), 1e-3) << "the kite is at rest";
  // The reference: a wing held at the fine run's final position.
  const V q{fine.number(last, "q.x"), fine.number(last, "q.y"), fine.number(last, "q.z")};
  const std::vector<double> ts{0, 1, 2, 3};
  PeriodicWing wing{PrescribedTrajectory(ts, std::vector<V>(4, q), std::vector<double>(4, fine.number(last, "CL")),
                                         std::vector<double>(4, fine.number(last, "psi")), 4.0),
                    WingInfo{"wing", std::sqrt(20.0 * 10.0), 10, 1.0}};
  wing.trajectory.set_anchor(V{0, 0, 0});
  Components c("wake: {type: vortex_loop, near_wake_time: 0.5, core_radius: 1.4}\nconvection: far\n");
  PeriodicWakeSettings s;
  s.wind = {10, 0, 0};
  s.near_wake_cutoff = cutoff;
  s.history = duration;
  s.quadrature.abs_tol = 1e-10;
  s.quadrature.rel_tol = 1e-12;
  const PeriodicWake periodic({wing}, c.wake, c.conv, s);
  const V ref = periodic.induced_velocity(q, duration, 0);
  auto induced = [&](const CsvTable& t) {
    const std::size_t r = t.rows() - 1;
    return V{t.number(r, "induced_x_1"), t.number(r, "induced_y_1"), t.number(r, "induced_z_1")};
  };
  const V u1 = induced(coarse), u2 = induced(medium), u3 = induced(fine);
  const double d12 = norm(u1 - u2), d23 = norm(u2 - u3);
  const V limit = u3 + (u3 - u2) / 3.0;  // Richardson, second order
  std::printf("kite at rest: marched differences %.3e / %.3e m/s (wake steps 0.04-0.02 / 0.02-0.01 s), Richardson "
              "limit vs periodic wake %.3e of %.4f m/s\n", d12, d23, norm(limit - ref), norm(ref));
  EXPECT_NEAR(d12 / d23, 4.0, 0.6);
  EXPECT_LT(norm(limit - ref), 1e-4 * norm(ref));
  EXPECT_LT(norm(u3 - ref), 2e-4 * norm(ref));
}

TEST(Examples, ProbeCircleAgreesWithTheWakeMarchedFromAVortexFreeStart) {
  // models/examples/probe_circle.yaml (hybrid wake of a wing on a circle,
  // adaptive quadrature of Eq. 18-19 over 6.5 periods of history) against an
  // independent method: the wake marched from a vortex-free start over the
  // same 6.5 periods (MarchedWake: one element per step, the midpoint rule in
  // the wake age) at the example's field points. The example's file, with
  // four changes that make the two hold the same wake: `free` convection
  // (`far` would make the build-up's early elements move differently), the
  // wing's own view (`observer: own`: both apply the near-wake cutoff), and
  // the time at the end of the history; and a tight quadrature tolerance.
  const std::string ex = std::string(test_paths::source_dir) + "/models/examples/";
  std::ifstream in(ex + "probe_circle.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), {});
  auto replace = [&](const std::string& a, const std::string& b) {
    ASSERT_NE(text.find(a), std::string::npos) << a;
    text.replace(text.find(a), a.size(), b);
  };
  // 6.5 periods exactly (the example's 68.07 s rounds it), so that the march
  // ends at the probe's time.
  const double P = 10.471975512, history = 6.5 * P;
  replace("convection: far", "convection: free");
  replace("  history: 68.07", fmt::format("  history: {}", history));
  replace("  time: 0\n", fmt::format("  time: {}\n  observer: own\n", history));
  replace("  tolerance: 1.0e-5", "  tolerance: 1.0e-10");
  replace("trajectory: circle_trajectory.csv", "trajectory: " + ex + "circle_trajectory.csv");
  const auto sc = load_scenario(write("probe_circle_free.yaml", text));
  const CsvTable pts_csv = CsvTable::read(ex + "probe_points.csv", {"x", "y", "z"});
  std::vector<V> pts;
  for (std::size_t i = 0; i < pts_csv.rows(); ++i)
    pts.push_back({pts_csv.number(i, "x"), pts_csv.number(i, "y"), pts_csv.number(i, "z")});
  const auto probe = probe_velocities(sc, pts);

  Components c("wake: {type: hybrid, other_loop_time: 10.47}\nconvection: free\n");
  PeriodicWing wing{PrescribedTrajectory::from_csv(ex + "circle_trajectory.csv", P), WingInfo{"wing", 44.72, 10, 0.749}};
  wing.trajectory.set_anchor(V{-400, 0, 0});
  auto worst = [&](int steps_per_period) {
    const double dt = P / steps_per_period;
    WakeMarcher m({wing}, c.wake, c.conv, V{12, 0, 0}, 0.5, dt);
    for (int k = 0; k < 13 * steps_per_period / 2; ++k) m.step();
    EXPECT_NEAR(m.time(), history, 1e-9);
    double w = 0, scale = 0;
    for (std::size_t i = 0; i < pts.size(); ++i) {
      w = std::max(w, norm(m.induced_velocity(pts[i], 0) - probe[i]));
      scale = std::max(scale, norm(probe[i]));
    }
    return std::pair{w, scale};
  };
  // 6.5 periods of 96, 192 and 384 steps. The differences fall (we measured
  // 1.5e-4, 2.0e-5 and 8.1e-6 m/s of 0.86 m/s: ratios 7.2 and 2.5, the
  // midpoint rule's O(dt^2) and smaller terms of either sign; not a clean order).
  const auto [e1, scale] = worst(96);
  const double e2 = worst(192).first, e3 = worst(384).first;
  std::printf("probe example against the marched wake: %.3e / %.3e / %.3e m/s (96 / 192 / 384 steps per period) of "
              "%.3e m/s\n", e1, e2, e3, scale);
  EXPECT_LT(e2, e1 / 2);
  EXPECT_LT(e3, e2 / 2);
  EXPECT_LT(e3, 2e-5 * scale);
}
