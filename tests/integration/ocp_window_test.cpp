// The window of influence (optimize.window: discrete | continuous, paper B
// Sect. 5.3 and the continuously moving window its Sect. 6.2 and 7 propose).
//
// The weight function on its own: the continuous window's edge is
// continuous in value, slope and curvature, its blend point-symmetric, so
// evenly spaced elements weigh exactly the discrete window's count wherever
// the observer is; the discrete weight is Eq. 56-57.
//
// Through the OCP, a closed form: the wing at the centre of a ring of equal
// vortex-loop elements whose normals lie along the ring's axis. By the
// ring's symmetry every element induces the same axial velocity u0 at the
// centre, so the rows' sum is u0 times the window's weight summed over the
// ring: (2 N_f + 1) M / N_w at every node and between them, for either
// window (the continuous one with elements entering and leaving its edge
// as the node moves). On a real orbit, the continuous window's profile has
// no jump where the discrete one's has (the interval boundaries), and the
// profile at the nodes is the NLP's own sum.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include <fmt/format.h>

#include "components.hpp"
#include "stored_optima.hpp"
#include "kitewake/ocp/periodic_ocp.hpp"
#include "kitewake/ocp/window_of_influence.hpp"

using namespace kitewake;
using namespace kitewake::testing;

namespace {

WindowOfInfluence continuous_window(int loop, int neighbours, double edge) {
  WindowOfInfluence w;
  w.continuous = true, w.loop = loop, w.neighbours = neighbours, w.edge = edge;
  return w;
}

}  // namespace

// Closed form of the quintic smooth step: s(1/2) = 1/2, s'(1/2) = 15/8, and
// at both ends of the edge the weight's one-sided value, slope and second
// difference agree (a linear blend, with slopes 0 and -1 meeting there, fails).
TEST(WindowOfInfluence, EdgeIsContinuousInValueSlopeAndCurvature) {
  EXPECT_DOUBLE_EQ(smooth_step(0.5), 0.5);
  const double h = 1e-5;
  EXPECT_NEAR((smooth_step(0.5 + h) - smooth_step(0.5 - h)) / (2 * h), 15.0 / 8.0, 1e-9);
  const auto w = continuous_window(16, 2, 1.0);
  EXPECT_EQ(w.continuous_weight(0.0, 0.3), 1.0);
  EXPECT_EQ(w.continuous_weight(0.0, 2.0), 1.0);  // the inner edge: N_f + 1/2 - e/2
  EXPECT_DOUBLE_EQ(w.continuous_weight(0.0, 2.5), 0.5);
  EXPECT_EQ(w.continuous_weight(0.0, 3.0), 0.0);  // the outer edge: N_f + 1/2 + e/2
  for (const double edge_at : {2.0, 3.0}) {
    auto f = [&](double d) { return w.continuous_weight(5.0, 5.0 + d); };
    const double left = (f(edge_at) - f(edge_at - h)) / h, right = (f(edge_at + h) - f(edge_at)) / h;
    EXPECT_NEAR(f(edge_at - h), f(edge_at + h), 1e-12) << "value at " << edge_at;
    EXPECT_NEAR(left, 0.0, 1e-8) << "slope inside " << edge_at;
    EXPECT_NEAR(right, 0.0, 1e-8) << "slope outside " << edge_at;
    const double curvature_in = (f(edge_at) - 2 * f(edge_at - h) + f(edge_at - 2 * h)) / (h * h);
    const double curvature_out = (f(edge_at + 2 * h) - 2 * f(edge_at + h) + f(edge_at)) / (h * h);
    EXPECT_NEAR(curvature_in, 0.0, 1e-3) << edge_at;
    EXPECT_NEAR(curvature_out, 0.0, 1e-3) << edge_at;
  }
  // Round the loop: the distance wraps, and the window is symmetric.
  EXPECT_DOUBLE_EQ(w.continuous_weight(15.6, 0.1), w.continuous_weight(0.6, 0.1 + 1.0));
  EXPECT_DOUBLE_EQ(w.continuous_weight(0.0, 2.7), w.continuous_weight(0.0, -2.7));
}

// Identity of the point-symmetric blend: with elements spaced by a divisor of
// the edge and of 2 N_f + 1 - e, the weights a node sees add up to the
// discrete window's count (2 N_f + 1) per window interval times the elements
// per interval, at any node position (random ones here).
TEST(WindowOfInfluence, EvenlySpacedElementsWeighTheDiscreteCountAnywhere) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> where(0.0, 16.0);
  for (const auto& [neighbours, per_interval, edge] :
       std::vector<std::tuple<int, int, double>>{{1, 1, 1.0}, {1, 3, 1.0}, {4, 3, 1.0}, {2, 2, 2.0}, {0, 2, 0.5}}) {
    const auto w = continuous_window(16, neighbours, edge);
    for (int trial = 0; trial < 50; ++trial) {
      const double observer = where(rng);
      double sum = 0, discrete = 0;
      for (int e = 0; e < 16 * per_interval; ++e) {
        const double shed = (e + 0.5) / per_interval;
        sum += w.continuous_weight(shed, observer);
        discrete += w.discrete_weight(static_cast<int>(std::floor(shed)), static_cast<int>(std::floor(observer)));
      }
      EXPECT_NEAR(sum, (2 * neighbours + 1) * per_interval, 1e-12) << neighbours << " " << per_interval;
      EXPECT_EQ(discrete, (2 * neighbours + 1) * per_interval);
    }
  }
}

// Eq. 56-57 on a loop of 16 window intervals, N_f = 1: the observer's
// interval and one on each side, round the loop's end.
TEST(WindowOfInfluence, DiscreteWeightIsEq56) {
  WindowOfInfluence w;
  w.loop = 16, w.neighbours = 1;
  for (int shed = 0; shed < 16; ++shed)
    EXPECT_EQ(w.discrete_weight(shed, 0), shed == 0 || shed == 1 || shed == 15 ? 1.0 : 0.0) << shed;
  EXPECT_EQ(w.discrete_weight(17, 0), 1.0);  // positions count round the loop
}

namespace {

// A one-wing OCP with a wake of plain vortex loops (none ignored) and one
// copy per element.
struct RingCase {
  std::unique_ptr<YamlComponents> c = std::make_unique<YamlComponents>(
      "dynamics: {type: single_kite, fictitious_forces: true}\nconvection: far\n"
      "wake: {type: vortex_loop, near_wake_time: 0, core_radius: 0}\n");
  PeriodicOcp ocp;
  explicit RingCase(OcpSettings s)
      : ocp(c->make<KiteDynamics>("dynamics", ComponentKind::dynamics),
            c->make<ElementWakeModel>("wake", ComponentKind::wake),
            c->make<ConvectionLaw>("convection", ComponentKind::convection), s) {}
};

OcpSettings ring_settings(bool continuous) {
  OcpSettings s;
  s.intervals = 8, s.degree = 3, s.role_reversal = false, s.phase_fix = "dq.z";
  s.induction = true, s.wake_elements = 24, s.duplicates = 0;
  s.window_intervals = 8, s.window_neighbours = 1;
  s.continuous_window = continuous, s.window_edge = 1.0;
  return s;
}

// The wing at the origin at every node, its 24 elements on a ring of radius R
// round it in the plane x = 0 (normals along x, chords along the ring), at
// rest (D = 0).
std::vector<double> ring_point(RingCase& rc, double R, double gamma) {
  const auto& V = rc.ocp.nlp().variables();
  const DaeLayout& L = rc.ocp.model().layout();
  const int pos = L.wings[0].position_index;
  std::vector<double> x = rc.ocp.initial();
  const std::string wing = L.wings[0].name;
  int placed = 0, centred = 0;
  for (std::size_t v = 0; v < V.size(); ++v) {
    const std::string& n = V[v].name;
    for (int c = 0; c < 3; ++c)
      if (n.front() == '[' && n.substr(n.find(' ') + 1) == L.states[pos + c].name) x[v] = 0.0, ++centred;
    int s = -1;
    char column[16] = {};
    if (std::sscanf(n.c_str(), ("element[" + wing + ",%d] %15s").c_str(), &s, column) != 2) continue;
    const double theta = 2 * std::numbers::pi * (s + 0.5) / 24;  // the element's place on the ring
    const std::string col = column;
    const std::map<std::string, double> e{
        {"p.x", 0.0}, {"p.y", R * std::cos(theta)}, {"p.z", R * std::sin(theta)}, {"strength", gamma},
        {"n.x", 1.0}, {"n.y", 0.0}, {"n.z", 0.0}, {"c.x", 0.0}, {"c.y", -std::sin(theta)},
        {"c.z", std::cos(theta)}, {"D.x", 0.0}, {"D.y", 0.0}, {"D.z", 0.0}};
    x[v] = e.at(col), ++placed;
  }
  EXPECT_EQ(placed, 24 * kElementSize);
  EXPECT_GT(centred, 8 * 3 * 3);
  return x;
}
}  // namespace

TEST(ContinuousWindow, RingOfEqualElementsAroundTheWingGivesTheClosedForm) {
  const double R = 60, gamma = 500;
  for (const bool continuous : {false, true}) {
    RingCase rc(ring_settings(continuous));
    const auto& V = rc.ocp.nlp().variables();
    const DaeLayout& L = rc.ocp.model().layout();
    const std::string wing = L.wings[0].name;
    std::vector<double> x = ring_point(rc, R, gamma);
    // One element's axial velocity at the centre, from the plugin alone.
    auto wake = rc.c->make<ElementWakeModel>("wake", ComponentKind::wake);
    WakeElement<double> one;
    one.position = {0.0, R * std::cos(std::numbers::pi / 24), R * std::sin(std::numbers::pi / 24)};
    one.circulation = gamma, one.normal = {1, 0, 0};
    one.chord = {0.0, -std::sin(std::numbers::pi / 24), std::cos(std::numbers::pi / 24)};
    one.width = rc.ocp.trajectory(x).element_width[0];
    const double u0 = wake->element_velocity(Vec3<double>{0, 0, 0}, one, ElementTag{0.5, true, AgeUnit::periods})[0];
    ASSERT_GT(std::abs(u0), 1e-6);
    const double expected = (2 * 1 + 1) * 24.0 / 8.0 * u0;  // (2 N_f + 1) M / N_w elements' worth
    const auto profile = rc.ocp.induced_velocity_profile(x, 5);
    ASSERT_EQ(profile.time.size(), 8u * (5 + 3));
    for (std::size_t n = 0; n < profile.time.size(); ++n)
      EXPECT_NEAR(profile.w[n][0], expected, 1e-12 * std::abs(expected))
          << (continuous ? "continuous" : "discrete") << " window, t = " << profile.time[n];
    // The NLP's rows hold the same sum at the nodes: w - sum = 0 at w = expected.
    std::vector<double> g;
    for (std::size_t v = 0; v < V.size(); ++v)
      if (V[v].name.find("w_" + wing + ".x") != std::string::npos && V[v].name.front() == '[') x[v] = expected;
    rc.ocp.nlp().evaluate_si(x, g);
    const auto& rows = rc.ocp.nlp().constraints_info();
    int checked = 0;
    for (std::size_t r = 0; r < rows.size(); ++r)
      if (rows[r].name.rfind("w_" + wing + ".x[", 0) == 0) {
        EXPECT_NEAR(g[r], 0.0, 1e-12 * std::abs(expected)) << rows[r].name;
        ++checked;
      }
    EXPECT_EQ(checked, 8 * 3);
  }
}

// The closest approach to an element (summary.json's closest_element) on the
// ring: every element's inner trailing filament R - w/2 from the wing (e_n x
// e_c points radially), neighbours 2 R sin(pi / 24) apart (the chord of the
// ring between two of the 24 centres), in closed form.
TEST(ContinuousWindow, ClosestElementApproachOnTheRingIsItsInnerFilamentOverTheChord) {
  const double R = 60;
  RingCase rc(ring_settings(false));
  const auto x = ring_point(rc, R, 500);
  const double w = rc.ocp.trajectory(x).element_width[0];
  const ElementApproach a = rc.ocp.closest_element_approach(x);
  EXPECT_EQ(a.wing, 0);
  EXPECT_NEAR(a.distance_m, R - w / 2, 1e-9);
  EXPECT_NEAR(a.spacing_m, 2 * R * std::sin(std::numbers::pi / 24), 1e-9);
  EXPECT_NEAR(a.ratio(), (R - w / 2) / (2 * R * std::sin(std::numbers::pi / 24)), 1e-9);
}

namespace {

// Case A of paper B (models/dual_kite_paper_a.yaml) at its stored optimum,
// with either window.
struct CaseA {
  std::unique_ptr<YamlComponents> c = std::make_unique<YamlComponents>(
      "dynamics: {type: dual_kite, fictitious_forces: true}\nconvection: far\n"
      "wake: {type: hybrid, near_wake_time: 1, own_loop_time: 1, other_loop_time: 2, core_radius: 4.5}\n");
  PeriodicOcp ocp;
  std::vector<double> x;
  static OcpSettings settings(bool continuous) {
    OcpSettings s;
    s.intervals = 8, s.degree = 4, s.role_reversal = true, s.phase_fix = "dq0.y";
    s.period_min = 1, s.period_max = 10, s.induction = true;
    s.wake_elements = 8, s.duplicates = 2, s.window_intervals = 8, s.window_neighbours = 1;
    s.continuous_window = continuous;
    return s;
  }
  explicit CaseA(bool continuous)
      : ocp(c->make<KiteDynamics>("dynamics", ComponentKind::dynamics),
            c->make<ElementWakeModel>("wake", ComponentKind::wake),
            c->make<ConvectionLaw>("convection", ComponentKind::convection), settings(continuous)) {
    int unused = 0;
    x = point_from(ocp, stored_optimum("dual_kite_case_a.json"), &unused);
    EXPECT_EQ(unused, 0);
  }
};

}  // namespace

// Between the nodes, where the NLP does not look: the profile at the nodes is
// the NLP's lifted w (its rows' sum); across each interval boundary the
// continuous window's profile is continuous, the discrete one's jumps as
// the window moves on by a window interval (Fig. 12's steps).
TEST(ContinuousWindow, ProfileIsContinuousWhereTheDiscreteWindowJumps) {
  double jump[2] = {0, 0};
  for (const bool continuous : {false, true}) {
    CaseA a(continuous);
    const auto t = a.ocp.trajectory(a.x);
    const auto p = a.ocp.induced_velocity_profile(a.x, 4);
    std::size_t node = 0;
    for (std::size_t n = 0; n < p.time.size(); ++n) {
      if (!p.at_node[n]) continue;
      for (int c = 0; c < 6; ++c) EXPECT_NEAR(p.w[n][c], t.w[node][c], 1e-8) << "node " << node;
      ++node;
    }
    EXPECT_EQ(node, t.time.size());
    // Sample r = 0 of interval k + 1 is the end node of interval k.
    for (std::size_t n = 1; n < p.time.size(); ++n)
      if (std::abs(p.time[n] - p.time[n - 1]) < 1e-12 * t.period)
        for (int c = 0; c < 6; ++c) jump[continuous] = std::max(jump[continuous], std::abs(p.w[n][c] - p.w[n - 1][c]));
  }
  std::printf("largest jump at an interval boundary: discrete window %.3g m/s, continuous %.3g m/s\n", jump[0],
              jump[1]);
  EXPECT_GT(jump[0], 0.1);
  EXPECT_LT(jump[1], 1e-9);
}
