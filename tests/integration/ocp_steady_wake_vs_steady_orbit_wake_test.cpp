// The OCP's steady wake (paper T at the loop's operating point: lifted loop
// averages by Radau quadrature over the nodes, src/ocp/steady_wake_blocks.hpp)
// against SteadyOrbitWake, simulate's independent sampling of the same loop
// (equally spaced instants of splines through it), at a stored optimum of
// the single kite with Gaunaa's far wake (tests/integration/optima/).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "components.hpp"
#include "kitewake/ocp/periodic_ocp.hpp"
#include "kitewake/sim/steady_orbit_wake.hpp"
#include "stored_optima.hpp"

using namespace kitewake;
using namespace kitewake::testing;

TEST(OcpSteadyWakeAgainstSteadyOrbitWake, AveragesInductionsAndVelocitiesAtAStoredOptimum) {
  YamlComponents c("dynamics: {type: single_kite, fictitious_forces: true, min_height: 50}\nwake: gaunaa\n");
  OcpSettings s;  // models/single_kite_trevisi.yaml
  s.intervals = 8, s.degree = 4, s.role_reversal = false, s.period_min = 4, s.period_max = 60;
  s.phase_fix = "dq.z", s.induction = true, s.window_neighbours = 2;
  auto wake = c.make<WakeModel>("wake", ComponentKind::wake);
  PeriodicOcp ocp(c.make<KiteDynamics>("dynamics", ComponentKind::dynamics), wake, nullptr, s);
  int unused = -1;
  const auto x = point_from(ocp, stored_optimum("single_kite_trevisi.json"), &unused);
  ASSERT_EQ(unused, 0);  // every stored value has its variable
  const OcpTrajectory t = ocp.trajectory(x);
  auto global = [&](const std::string& name) {
    for (std::size_t i = 0; i < ocp.nlp().variables().size(); ++i)
      if (ocp.nlp().variables()[i].name == "steady wake " + name) return x[i];
    ADD_FAILURE() << "no variable 'steady wake " << name << "'";
    return 0.0;
  };
  const auto wings = loop_of(ocp, t, 16);
  const Vec3<double> wind{ocp.model().layout().parameters[2].nominal, 0, 0};  // uniform wind_speed along x
  ASSERT_EQ(ocp.model().layout().parameters[2].name, "wind_speed");
  const SteadyOrbitWake ref(wings.front(), dynamic_cast<const SteadyWakeModel&>(*wake), wind, 2048);
  const auto& m = ref.averages();
  // The averages: Radau quadrature of the collocation polynomials (exact to
  // degree 2d - 2 per interval) against 2048 equally spaced samples of the
  // splines; the speed is the velocity state's average in the OCP and the
  // spline's derivative in the simulation (we get 1.5e-6 for R_0 and 9e-6
  // for u_0, relative).
  const double R = m.radius;
  const char* xyz[3] = {"x", "y", "z"};
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(global(std::string("centre.") + xyz[k]), m.centre[k], 1e-5 * R) << "centre " << k;
    EXPECT_NEAR(global(std::string("anchor.") + xyz[k]), m.anchor[k], 1e-9) << "anchor " << k;
  }
  EXPECT_NEAR(global("C_L"), m.lift_coefficient, 1e-5 * m.lift_coefficient);
  EXPECT_NEAR(global("speed"), m.speed, 3e-5 * m.speed);
  EXPECT_NEAR(global("radius"), m.radius, 1e-5 * m.radius);
  EXPECT_NEAR(global("wind_along_axis"), m.wind_along_axis, 1e-6 * m.wind_along_axis);
  // The model's far-wake inductions at the two operating points (we get 9e-6
  // relative; Gaunaa's far wake has no radial part).
  const double a_far = ref.induction().axial_induction - ref.induction().near_axial_induction;
  std::printf("a_far %.8g (OCP %.8g), a_r %.8g (OCP %.8g), R_0 %.6g m (OCP %.6g), u_0 %.6g m/s (OCP %.6g)\n", a_far,
              global("axial_far"), ref.induction().radial_induction, global("radial"), m.radius, global("radius"),
              m.speed, global("speed"));
  ASSERT_GT(a_far, 1e-3);  // a wake that is felt
  EXPECT_NEAR(global("axial_far"), a_far, 1e-4 * a_far);
  EXPECT_NEAR(global("radial"), ref.induction().radial_induction, 1e-4 * std::abs(ref.induction().radial_induction) + 1e-9);
  // The induced velocity at the wing at every node.
  double worst = 0, scale = 0;
  for (std::size_t n = 0; n < t.time.size(); ++n) {
    const Vec3<double> w = ref.induced_velocity(t.time[n]);
    worst = std::max(worst, std::hypot(t.w[n][0] - w.x, t.w[n][1] - w.y, t.w[n][2] - w.z));
    scale = std::max(scale, norm(w));
  }
  std::printf("max |w_ocp - w_steady_orbit| = %.3g m/s of max |w| %.4g m/s\n", worst, scale);
  EXPECT_LT(worst, 1e-4 * scale);  // we get 9e-6
}
