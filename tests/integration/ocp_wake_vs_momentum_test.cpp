// The element wake's axial induction against the momentum balance of the
// orbit it belongs to (actuator-disk theory, no vortex in it), at case A's
// stored optimum (models/dual_kite_paper_a.yaml, tests/integration/optima/).
//
// The wings sweep a loop of area A across the wind and the tether pulls
// with T_x along it: C_T = T_x / (rho U^2 A / 2) = 4 a (1 - a) gives the
// mean axial induction a of a disk carrying that thrust. The element wake's
// mean w_x at the wings over the period should be about -a U when the loop
// is wide against the wake's spacing, as case A's is (radius about 190 m,
// the wake convected about 120 m per loop). The comparison is loose by
// nature (the induction at a crosswind annulus is not the disk's average,
// and the nodes are weighted evenly here); we measured -1.28 m/s against
// momentum's -1.21 m/s (6 %). docs/examples/loop_momentum.py does the same
// for any optimize output.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "commands/optimize/momentum_balance.hpp"
#include "components.hpp"
#include "stored_optima.hpp"
#include "kitewake/ocp/periodic_ocp.hpp"

using namespace kitewake;
using namespace kitewake::testing;

TEST(OcpWakeAgainstMomentum, CaseAMeanAxialInductionIsTheActuatorDisksForItsThrust) {
  YamlComponents c(
      "dynamics: {type: dual_kite, fictitious_forces: true}\nconvection: far\n"
      "wake: {type: hybrid, near_wake_time: 1, own_loop_time: 1, other_loop_time: 2, core_radius: 4.5}\n");
  OcpSettings s;
  s.intervals = 8, s.degree = 4, s.role_reversal = true, s.phase_fix = "dq0.y";
  s.period_min = 1, s.period_max = 10, s.induction = true;
  s.wake_elements = 8, s.duplicates = 2, s.window_intervals = 8, s.window_neighbours = 1;
  PeriodicOcp ocp(c.make<KiteDynamics>("dynamics", ComponentKind::dynamics),
                  c.make<ElementWakeModel>("wake", ComponentKind::wake),
                  c.make<ConvectionLaw>("convection", ComponentKind::convection), s);
  int unused = 0;
  const auto x = point_from(ocp, stored_optimum("dual_kite_case_a.json"), &unused);
  ASSERT_EQ(unused, 0);
  const OcpTrajectory t = ocp.trajectory(x);
  const DaeLayout& L = ocp.model().layout();
  const int q0 = L.anchor_position_index, force = ocp.output_index("tether_force");
  ASSERT_GE(q0, 0);
  // The loop: wing 1 over the half period, then wing 2 (role reversal).
  std::vector<double> ys, zs;
  for (int wing = 0; wing < 2; ++wing)
    for (const auto& xn : t.x) {
      const int p = L.wings[wing].position_index;
      ys.push_back(xn[p + 1]), zs.push_back(xn[p + 2]);
    }
  double area = 0;
  for (std::size_t i = 0; i < ys.size(); ++i) {
    const std::size_t j = (i + 1) % ys.size();
    area += 0.5 * (ys[i] * zs[j] - ys[j] * zs[i]);
  }
  area = std::abs(area);
  double thrust = 0, w_x = 0, wind = 0;
  for (std::size_t n = 0; n < t.x.size(); ++n) {
    const double* p = &t.x[n][q0];
    thrust += t.outputs[n][force] * p[0] / std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    for (int wing = 0; wing < 2; ++wing) w_x += t.w[n][3 * wing];
  }
  thrust /= t.x.size(), w_x /= 2 * t.x.size();
  {  // the model's wind at wing 1 at the first node (uniform in this model)
    std::vector<WingState<double>> ws(2);
    DaeArguments<double> a;
    const std::vector<double> xd(t.x[0].size(), 0.0);
    std::vector<Vec3<double>> w(2);
    a.xdot = xd, a.x = t.x[0], a.u = t.u[0], a.z = t.z[0], a.theta = t.theta, a.induced = w;
    ocp.model().wing_states(a, ws);
    wind = ws[0].wind.x;
  }
  const double rho = 1.225, ct = thrust / (0.5 * rho * wind * wind * area);
  ASSERT_LT(ct, 1.0);
  const double a = (1 - std::sqrt(1 - ct)) / 2;
  std::printf("case A: loop area %.0f m^2, T_x %.1f kN, U %.2f m/s, C_T %.3f, momentum -a U %.3f m/s, element wake "
              "mean w_x %.3f m/s\n", area, thrust / 1e3, wind, ct, -a * wind, w_x);
  EXPECT_NEAR(w_x, -a * wind, 0.15 * a * wind);
  // summary.json's momentum_balance is the same balance, written once more
  // here (the wind along x in this model).
  const auto m = momentum_balance(ocp, t, rho);
  ASSERT_TRUE(m);
  EXPECT_NEAR(m->area_m2, area, 1e-9 * area);
  EXPECT_NEAR(m->thrust_N, thrust, 1e-9 * thrust);
  EXPECT_NEAR(m->wind_mps, wind, 1e-12 * wind);
  EXPECT_NEAR(m->thrust_coefficient, ct, 1e-9 * ct);
  ASSERT_TRUE(m->axial_induction);
  EXPECT_NEAR(*m->axial_induction, a, 1e-9 * a);
  EXPECT_NEAR(m->induced_along_wind_mps, w_x, 1e-12);
}
