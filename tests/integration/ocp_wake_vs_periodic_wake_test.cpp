// The OCP's wake transcription against the independent periodic wake of
// `simulate periodic_orbit` on the same orbit, at every collocation node of a
// stored optimum (tests/integration/optima/, made by make_optima.sh).
//
// The OCP lifts M elements per wing and period, shed at interval midpoints,
// with N_d + 1 copies each and a window of influence (paper B Eq. 48, 51,
// 56-58), and with role reversal each tracked element stands for both wings'
// elements (copy m was shed by wing (i + m) mod 2). PeriodicWake integrates
// Eq. 19 by adaptive quadrature over the wake's age on splines through the
// nodes: no element, copy or window in it. So the two agree only when the
// transcription picks the right copies, shedders, ages, strengths and
// convection, and they converge as M grows (midpoint rule with the own near
// wake's cut at an age between two elements: first order in 1/M).
//
// With K loops per period the periodic wake sees one orbit of period T (it
// has no notion of loops either): the OCP's copies must count periods and its
// ages run across the loops.
//
// The window (Eq. 56-57) is the one piece the periodic wake has no notion
// of: with plain periodicity N_w = K, N_f = 0 is the whole loop; with role
// reversal the loop has 2 N_w intervals and the window at most 2 N_w - 1, so
// the elements the window leaves out (those shed in the interval opposite the
// observer) are summed here from PeriodicWake's own elements by a fine
// midpoint rule and taken off its total.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include <fmt/format.h>

#include "components.hpp"
#include "stored_optima.hpp"
#include "kitewake/ocp/periodic_ocp.hpp"
#include "kitewake/sim/periodic_wake.hpp"

using namespace kitewake;
using namespace kitewake::testing;

namespace {

struct Case {
  std::string optimum;    // file in optima/
  std::string dynamics;   // YAML of the dynamics, as in the scenario that made it
  std::string convection;
  // The hybrid's ages in units of T (optimize's clock); the periodic wake
  // gets the same times in seconds.
  double near_wake, own_loop, other_loop, core_radius;
  double core_growth = 0;  // m^2/s: the OCP ages elements by T, the periodic wake in seconds
  OcpSettings settings;  // N, d, periodicity, phase fix of the scenario
};

std::string hybrid_yaml(const Case& c, double unit) {
  auto age = [&](double a) { return std::isfinite(a) ? fmt::format("{}", a * unit) : std::string(".inf"); };
  return fmt::format(
      "{{type: hybrid, near_wake_time: {}, own_loop_time: {}, other_loop_time: {}, core_radius: {}, "
      "core_growth_viscosity: {}}}",
      age(c.near_wake), age(c.own_loop), age(c.other_loop), c.core_radius, c.core_growth);
}

// The OCP of a case with M elements per wing and period, at the stored
// optimum, with the widest window: the whole loop (plain periodicity), all
// but the opposite interval (role reversal).
struct OcpAtOptimum {
  std::unique_ptr<kitewake::testing::YamlComponents> components;
  std::unique_ptr<PeriodicOcp> ocp;
  OcpTrajectory t;
};
std::string components_yaml(const Case& c) {
  return "dynamics: " + c.dynamics + "\nconvection: " + c.convection + "\n";
}
OcpAtOptimum ocp_at_optimum(const Case& c, int M) {
  OcpSettings s = c.settings;
  s.induction = true, s.wake_elements = M;
  s.window_intervals = s.role_reversal ? s.intervals : s.loops_per_period;
  const int loop = (s.role_reversal ? 2 : 1) * s.window_intervals / s.loops_per_period;
  s.window_neighbours = (loop - 1) / 2;
  OcpAtOptimum o;
  o.components = std::make_unique<kitewake::testing::YamlComponents>(components_yaml(c) + "wake: " + hybrid_yaml(c, 1.0) + "\n");
  auto& oc = *o.components;
  o.ocp = std::make_unique<PeriodicOcp>(oc.make<KiteDynamics>("dynamics", ComponentKind::dynamics),
                                        oc.make<ElementWakeModel>("wake", ComponentKind::wake),
                                        oc.make<ConvectionLaw>("convection", ComponentKind::convection), s);
  int unused = -1;
  const auto x = point_from(*o.ocp, stored_optimum(c.optimum), &unused);
  EXPECT_EQ(unused, 0);  // every stored value has its variable
  o.t = o.ocp->trajectory(x);
  return o;
}

// The periodic wake's induced velocity at each wing and node of the loop
// `o` flies, less what the OCP's window leaves out: [node][3 wing + c].
std::vector<std::vector<double>> periodic_wake_at_nodes(const Case& c, const OcpAtOptimum& o) {
  const PeriodicOcp& ocp = *o.ocp;
  const OcpSettings& s = ocp.settings();
  const OcpTrajectory& t = o.t;
  const double T = t.period;
  const DaeLayout& L = ocp.model().layout();
  const int nw = static_cast<int>(L.wings.size());
  kitewake::testing::YamlComponents sc(components_yaml(c) + "wake: " + hybrid_yaml(c, T) + "\n");
  auto wake = sc.make<ElementWakeModel>("wake", ComponentKind::wake);
  PeriodicWakeSettings ps;
  {  // the model's wind at the first node (uniform in these cases)
    std::vector<WingState<double>> ws(nw);
    DaeArguments<double> a;
    const std::vector<double> xd(t.x[0].size(), 0.0);
    std::vector<Vec3<double>> w(nw);
    a.xdot = xd, a.x = t.x[0], a.u = t.u[0], a.z = t.z[0], a.theta = t.theta, a.induced = w;
    ocp.model().wing_states(a, ws);
    ps.wind = ws[0].wind;
  }
  // Every copy the OCP can keep: ages up to (N_d + 1) T; the model's forms
  // decide the rest (the own near wake is `ignored`).
  ps.history = (s.duplicates + 1) * T;
  ps.near_wake_cutoff = 0, ps.other_wake_start = 0;
  ps.quadrature.rel_tol = 1e-8, ps.quadrature.abs_tol = 1e-9;
  ps.fixed_point_tolerance = 1e-8;
  const PeriodicWake ref(loop_of(ocp, t, 8), wake, sc.make<ConvectionLaw>("convection", ComponentKind::convection), ps);

  // The window's positions are round one loop of the K (optimize.loops_per_period).
  const int Nw = s.window_intervals, Nf = s.window_neighbours;
  const int loop = (s.role_reversal ? 2 : 1) * Nw / s.loops_per_period;
  std::vector<std::vector<double>> out;
  for (std::size_t n = 0; n < t.time.size(); ++n) {
    const double tn = t.time[n] / T;  // node time in T
    const int k = static_cast<int>(n) / s.degree, kw = k * Nw / s.intervals;
    out.emplace_back();
    for (int l = 0; l < nw; ++l) {
      const int p = L.wings[l].position_index;
      const Vec3<double> q{t.x[n][p], t.x[n][p + 1], t.x[n][p + 2]};
      Vec3<double> w = ref.induced_velocity(q, t.time[n], l);
      // Take off what the window leaves out (paper B Eq. 56-57, written here
      // again): tracked wing i's elements shed in window interval ke of the
      // loop, when ke is more than N_f intervals from the observer's; copy m
      // of them was shed by wing (i + m) mod 2 (role reversal).
      const int obs = s.role_reversal ? kw + l * Nw : kw;
      for (int i = 0; i < nw; ++i)
        for (int j = 0; j < Nw; ++j) {
          const int ke = j + (s.role_reversal ? i * Nw : 0);
          int dist = std::abs(ke - obs) % loop;
          dist = std::min(dist, loop - dist);
          if (dist <= Nf) continue;
          const int fine = 400;
          for (int f = 0; f < fine; ++f) {
            const double sigma = (j + (f + 0.5) / fine) / Nw;  // shedding time in T
            const int m0 = sigma <= tn ? 0 : 1;
            for (int m = m0; m <= m0 + s.duplicates; ++m) {
              const int shedder = s.role_reversal ? (i + m) % 2 : i;
              const double age = (tn - sigma + m) * T;
              const WakeElement<double> e = ref.element(shedder, t.time[n], age);
              const double ds = norm(ref.apparent_wind(shedder, t.time[n] - age)) * T / (Nw * fine);
              w -= wake->element_velocity(q, e, ElementTag{age, shedder == l, AgeUnit::seconds}) * ds;
            }
          }
        }
      out.back().insert(out.back().end(), {w.x, w.y, w.z});
    }
  }
  return out;
}

// The OCP's induced velocity converges to the periodic wake's as M grows:
// each doubling at least 3x closer from M = 8 to 32 (we get 3.5-16x), and
// at M = 32 within `bound` of max |w|. What stays (0.1-0.3 % of max |w| at
// M = 64-128, falling slowly) is the collocation's own error: the OCP sheds
// with the interpolated velocity state, the periodic wake with the
// derivative of the interpolated position.
// Returns the periodic wake's velocities (the reference).
std::vector<std::vector<double>> expect_convergence(const Case& c, const char* what, double bound) {
  std::vector<OcpAtOptimum> ocps;
  const int K = c.settings.loops_per_period;  // M per loop as at K = 1
  for (int M : {8, 16, 32}) ocps.push_back(ocp_at_optimum(c, K * M));
  // The loop is the stored one whatever M: the reference once, from the first.
  const auto ref = periodic_wake_at_nodes(c, ocps.front());
  double scale = 0;
  for (const auto& r : ref)
    for (std::size_t k = 0; k + 2 < r.size(); k += 3) scale = std::max(scale, std::hypot(r[k], r[k + 1], r[k + 2]));
  EXPECT_GT(scale, 0.1) << what;  // the wake is felt (m/s)
  std::vector<double> errors;
  for (const OcpAtOptimum& o : ocps) {
    const int M = o.ocp->settings().wake_elements;
    double e = 0;
    for (std::size_t n = 0; n < ref.size(); ++n)
      for (std::size_t k = 0; k + 2 < ref[n].size(); k += 3)
        e = std::max(e, std::hypot(o.t.w[n][k] - ref[n][k], o.t.w[n][k + 1] - ref[n][k + 1], o.t.w[n][k + 2] - ref[n][k + 2]));
    errors.push_back(e);
    std::printf("%s: M = %2d: max |w_ocp - w_periodic| = %.4g m/s (%.3g of max |w| %.4g m/s)\n", what, M, e,
                e / scale, scale);
  }
  for (std::size_t k = 1; k < errors.size(); ++k) EXPECT_LT(errors[k], errors[k - 1] / 3) << what << " M step " << k;
  EXPECT_LT(errors.back(), bound * scale) << what;
  return ref;
}

Case single_kite_plain() {
  Case c;
  c.optimum = "single_kite_hybrid.json";
  c.dynamics = "{type: single_kite, fictitious_forces: true, min_height: 50}";
  c.convection = "far";
  c.near_wake = 0.5, c.own_loop = 0.5, c.other_loop = INFINITY, c.core_radius = 1.4;
  c.settings.intervals = 8, c.settings.degree = 4, c.settings.role_reversal = false;
  c.settings.period_min = 4, c.settings.period_max = 60, c.settings.phase_fix = "dq.z";
  c.settings.duplicates = 2;
  return c;
}

// The optimum of models/single_kite_two_loops.yaml: two loops per period,
// which differ (by up to 12 m across the wind), in one period of 8 s.
Case single_kite_two_loops() {
  Case c = single_kite_plain();
  c.optimum = "single_kite_two_loops.json";
  c.near_wake = 0.25, c.own_loop = 0.25;  // half a loop, in periods
  c.settings.intervals = 16, c.settings.loops_per_period = 2;
  c.settings.period_min = 8, c.settings.period_max = 120;
  c.settings.duplicates = 1;
  return c;
}

Case dual_kite_role_reversal() {
  Case c;
  c.optimum = "dual_kite_case_a.json";
  c.dynamics = "{type: dual_kite, fictitious_forces: true}";
  c.convection = "far";
  c.near_wake = 1, c.own_loop = 1, c.other_loop = 2, c.core_radius = 4.5;
  c.settings.intervals = 8, c.settings.degree = 4, c.settings.role_reversal = true;
  c.settings.period_min = 1, c.settings.period_max = 10, c.settings.phase_fix = "dq0.y";
  c.settings.duplicates = 2;
  return c;
}

}  // namespace

TEST(OcpWakeAgainstPeriodicWake, PlainPeriodicitySingleKiteHybridConvergesToTheQuadrature) {
  expect_convergence(single_kite_plain(), "single kite, periodic", 0.01);
}

TEST(OcpWakeAgainstPeriodicWake, RoleReversalDualKiteCaseAConvergesToTheQuadrature) {
  expect_convergence(dual_kite_role_reversal(), "dual kite, role reversal", 0.01);
}

TEST(OcpWakeAgainstPeriodicWake, TwoLoopsPerPeriodSingleKiteHybridConvergesToTheQuadrature) {
  expect_convergence(single_kite_two_loops(), "single kite, two loops per period", 0.01);
}

// Cores that grow with age (wake.core_growth_viscosity, Lamb-Oseen's law):
// the OCP gives each copy the age (node time - shedding time + m) T in
// seconds through the NLP's T, the periodic wake its quadrature age tau; the
// two orbits' loops pass within a few core radii of the older loop's
// filaments, so the growth changes what the wing sees. At 2 m^2/s a core of
// 1.4 m at shedding is 6.5 m a loop (4 s) later.
TEST(OcpWakeAgainstPeriodicWake, TwoLoopsWithCoresGrowingWithAgeConvergeToTheQuadrature) {
  Case c = single_kite_two_loops();
  c.core_growth = 2.0;
  const auto grown = expect_convergence(c, "single kite, two loops, cores growing", 0.01);
  const auto fixed = periodic_wake_at_nodes(single_kite_two_loops(), ocp_at_optimum(single_kite_two_loops(), 32));
  double moved = 0, scale = 0;
  for (std::size_t n = 0; n < fixed.size(); ++n)
    for (std::size_t k = 0; k + 2 < fixed[n].size(); k += 3) {
      moved = std::max(moved, std::hypot(grown[n][k] - fixed[n][k], grown[n][k + 1] - fixed[n][k + 1],
                                         grown[n][k + 2] - fixed[n][k + 2]));
      scale = std::max(scale, std::hypot(fixed[n][k], fixed[n][k + 1], fixed[n][k + 2]));
    }
  std::printf("the growth moves the periodic wake's velocity at the wing by up to %.4g m/s (%.3g of max |w|)\n",
              moved, moved / scale);
  EXPECT_GT(moved, 0.05 * scale);  // more than the 1 % the comparison allows
}
