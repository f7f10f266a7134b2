// The OCP's loop quadratures at orbits given in closed form: the objective
// (paper B Eq. 35, the average of an output by Radau quadrature over the
// nodes) and the steady wake's loop averages (src/ocp/steady_wake_blocks.hpp)
// against the integrals by hand.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "components.hpp"
#include "kitewake/ocp/periodic_ocp.hpp"
#include "kitewake/ocp/radau.hpp"

using namespace kitewake;

namespace {
int variable(const PeriodicOcp& ocp, const std::string& name) {
  const auto& V = ocp.nlp().variables();
  for (std::size_t i = 0; i < V.size(); ++i)
    if (V[i].name == name) return static_cast<int>(i);
  ADD_FAILURE() << "no variable '" << name << "'";
  return 0;
}
}  // namespace

// The tether force lambda |q| made a polynomial of degree 2d - 2 in time
// over the period (what Radau IIA with d points integrates exactly on each
// interval): its average, and the objective -average / reference, are
// integral p(t) dt / T by hand.
TEST(OcpQuadrature, ObjectiveIsTheAverageOfAPolynomialTetherForceByHand) {
  kitewake::testing::YamlComponents c("dynamics: {type: single_kite}\n");
  OcpSettings s;
  s.intervals = 5, s.degree = 3, s.role_reversal = false, s.period_min = 4, s.period_max = 60;
  PeriodicOcp ocp(c.make<KiteDynamics>("dynamics", ComponentKind::dynamics), nullptr, nullptr, s);
  auto x = ocp.initial();
  const double T = 7.5;
  x[ocp.period_index()] = T;
  // p(s) = F0 (1 + 0.4 s - 1.1 s^3 + 0.9 s^4), s = t / T: average F0 (1 + 0.2 - 0.275 + 0.18).
  const double F0 = 2.0e4;
  auto p = [&](double sn) { return F0 * (1 + 0.4 * sn - 1.1 * sn * sn * sn + 0.9 * sn * sn * sn * sn); };
  const auto rc = radau_collocation(s.degree);
  for (int k = 0; k < s.intervals; ++k)
    for (int j = 1; j <= s.degree; ++j) {
      const std::string node = fmt::format("[{},{}] ", k, j);
      const double qn = std::hypot(x[variable(ocp, node + "q.x")], x[variable(ocp, node + "q.y")],
                                   x[variable(ocp, node + "q.z")]);
      x[variable(ocp, node + "lambda")] = p((k + rc.points[j - 1]) / s.intervals) / qn;
    }
  const double exact = F0 * (1 + 0.2 - 0.275 + 0.18);
  const int force = ocp.output_index("tether_force");
  EXPECT_NEAR(ocp.average_output(x, force), exact, 1e-12 * exact);
  // The NLP's objective with only the power term: - average / reference.
  ocp.weights() = OcpWeights{1, 0, 0, 0, 1, 0};
  ocp.set_objective_reference_value(1000.0);
  double f = 0;
  ASSERT_TRUE(ocp.nlp().objective(ocp.nlp().to_scaled(x), f));
  EXPECT_NEAR(f, -exact / 1000.0, 1e-12 * exact / 1000.0);
  // The regularization of the controls: weight / N * sum over intervals of
  // (u / scale)^2, here one control at 0.2 of its scale on every interval.
  ocp.weights() = OcpWeights{0, 0, 0, 1, 1, 0};
  const auto& L = ocp.model().layout();
  for (int k = 0; k < s.intervals; ++k)
    x[variable(ocp, fmt::format("[{}] {}", k, L.controls[0].name))] = 0.2 * L.controls[0].scale;
  ASSERT_TRUE(ocp.nlp().objective(ocp.nlp().to_scaled(x), f));
  EXPECT_NEAR(f, 0.04, 1e-14);
}

// The single kite's guess orbit is a circle of radius l sin(beta) about the
// cone's axis l cos(beta) e_c, flown at 40 m/s at C_L 0.8 (models/single_kite):
// the steady wake's lifted loop averages at it are the circle's by hand.
TEST(OcpQuadrature, SteadyWakeLoopAveragesOfACircleByHand) {
  kitewake::testing::YamlComponents c("dynamics: {type: single_kite, wind_speed: 9}\nwake: gaunaa\n");
  OcpSettings s;
  s.intervals = 8, s.degree = 4, s.role_reversal = false, s.period_min = 1, s.period_max = 60, s.induction = true;
  s.window_neighbours = 2;
  PeriodicOcp ocp(c.make<KiteDynamics>("dynamics", ComponentKind::dynamics), c.make<WakeModel>("wake", ComponentKind::wake),
                  nullptr, s);
  auto x = ocp.initial();
  ocp.lift_wake(x);
  const double l = 400, beta = 15 * std::numbers::pi / 180, el = std::numbers::pi / 6;
  const double R = l * std::sin(beta);
  const Vec3<double> centre = Vec3<double>{std::cos(el), 0, std::sin(el)} * (l * std::cos(beta));
  const char* xyz[3] = {"x", "y", "z"};
  // Centre: the Radau nodes' average of cos and sin over 8 intervals (not
  // exact for a trigonometric orbit, but to far below 1e-7 R).
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(x[variable(ocp, std::string("steady wake centre.") + xyz[k])], centre[k], 1e-7 * R) << xyz[k];
    EXPECT_NEAR(x[variable(ocp, std::string("steady wake anchor.") + xyz[k])], 0.0, 1e-12) << xyz[k];
  }
  EXPECT_NEAR(x[variable(ocp, "steady wake radius")], R, 1e-7 * R);
  EXPECT_NEAR(x[variable(ocp, "steady wake speed")], 40.0, 1e-10);
  EXPECT_NEAR(x[variable(ocp, "steady wake C_L")], 0.8, 1e-12);
  // The wind 9 m/s along x on the axis at 30 degrees elevation.
  EXPECT_NEAR(x[variable(ocp, "steady wake wind_along_axis")], 9 * std::cos(el), 1e-7);
}
