// Paper T against paper B on the same physics: one wing on a circle across
// the wind, its own wake beyond half a loop (paper T's far wake: the
// near wake is the first half rotation, Sect. 2), as paper T's steady model
// predicts it and as the continuous loop and dipole wakes of paper B give it
// when convected at the axial speed paper T's closure assigns the far wake
// (u_0 / lambda_0: the same helix pitch). The orbit-averaged axial induced
// velocity of each, over a table of kappa_0 and C_L (docs/validation.md).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "components.hpp"
#include "kitewake/sim/periodic_wake.hpp"
#include "kitewake/sim/prescribed_trajectory.hpp"

using namespace kitewake;
using V = Vec3<double>;

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kSpan = 40, kAR = 20, kWind = 10, kLambda = 6;

struct Comparison {
  double steady_far = 0;  // a_z - a_near of the steady model (exact sums, Eq. 36-37)
  double steady_fit = 0;  // the same with the fits (Eq. 38)
  double gaunaa = 0;      // Gaunaa et al.'s far wake (paper T Eq. 53)
  double loops = 0, dipoles = 0;  // -<w_x> / v_r of the element wakes
  double lambda0 = 0;
};

// A circle of radius R in the plane x = 0 across the wind (+x), speed
// lambda v_r, C_L constant, the tether anchor far upstream on the axis so
// the lift is along the axis (paper T's wing: span radial, lift axial).
PeriodicWing circle(double radius, double cl) {
  const int n = 128;
  const double u0 = kLambda * kWind, period = 2 * kPi * radius / u0;
  std::vector<double> t, c(n, cl), psi(n, 0.0);
  std::vector<V> q;
  for (int k = 0; k < n; ++k) {
    t.push_back(period * k / n);
    const double a = 2 * kPi * k / n;
    q.push_back({0, radius * std::cos(a), radius * std::sin(a)});
  }
  PeriodicWing w{PrescribedTrajectory(t, q, c, psi, period), WingInfo{"wing", kSpan, kAR, 1.0}};
  w.trajectory.set_anchor(V{-1e5, 0, 0});
  return w;
}

Comparison compare(double kappa0, double cl) {
  const double radius = kSpan / 2 / kappa0;
  kitewake::testing::YamlComponents steady("wake: {type: trevisi_steady, closure: implicit, far_wake: exact}\n");
  SteadyOperatingPoint<double> op;
  op.lift_coefficient = cl, op.inverse_turning_ratio = kappa0, op.aspect_ratio = kAR, op.wing_speed_ratio = kLambda;
  const auto in = steady.make<SteadyWakeModel>("wake", ComponentKind::wake)->steady_induction(op);
  kitewake::testing::YamlComponents fit("wake: {type: trevisi_steady, closure: implicit, far_wake: fit}\n");
  const auto in_fit = fit.make<SteadyWakeModel>("wake", ComponentKind::wake)->steady_induction(op);
  kitewake::testing::YamlComponents gaunaa("wake: gaunaa\n");
  const auto in_g = gaunaa.make<SteadyWakeModel>("wake", ComponentKind::wake)->steady_induction(op);
  Comparison r;
  r.gaunaa = in_g.axial_induction - in_g.near_axial_induction;
  r.steady_far = in.axial_induction - in.near_axial_induction;
  r.steady_fit = in_fit.axial_induction - in_fit.near_axial_induction;
  r.lambda0 = in.torsional_parameter;
  const PeriodicWing wing = circle(radius, cl);
  const double period = wing.trajectory.period();
  for (const char* form : {"vortex_loop", "vortex_dipole"}) {
    kitewake::testing::YamlComponents c(std::string("wake: ") + form + "\nconvection: free\n");
    PeriodicWakeSettings s;
    // The wake moves downstream at u_0 / lambda_0 (paper T's pitch h_0 = 2 pi R_0 / lambda_0).
    s.wind = {kLambda * kWind / r.lambda0, 0, 0};
    s.near_wake_cutoff = 0.5 * period;
    s.history = 60 * period;
    s.quadrature.abs_tol = 1e-7;
    s.quadrature.rel_tol = 1e-8;
    const PeriodicWake w({wing}, c.make<ElementWakeModel>("wake", ComponentKind::wake),
                         c.make<ConvectionLaw>("convection", ComponentKind::convection), s);
    double mean = 0;
    const int samples = 4;  // the circle is steady: the induction is the same all round
    for (int k = 0; k < samples; ++k) mean += w.induced_at_wing(0, period * k / samples).x / samples;
    (std::string(form) == "vortex_loop" ? r.loops : r.dipoles) = -mean / kWind;
  }
  return r;
}

}  // namespace

// The loops agree with paper T's exact sums once paper T's circulation is
// used: paper T takes Gamma from the tangential speed u_0 (Gamma_0 = 2 b u_0
// C_L / (pi AR)), paper B from the apparent wind, |u_a| = u_0 sqrt(1 +
// 1/lambda_0^2) here (the wake's axial speed is u_0 / lambda_0). Measured
// after that factor: 0.3-1.1 % over the table, largest at kappa_0 = 0.3
// (paper T's ring idealization of the helix, Fig. 2b, is for large lambda_0
// and small kappa_0). The dipoles are the loops' far field: within 0.4 % of
// them at kappa_0 <= 0.1, 4 % at 0.3, where a turn's ring is no longer far
// from the wing compared with its width (the dipole is the loop's far field).
// The fits of Eq. 38 and Gaunaa's model are printed beside them, not asserted.
TEST(SteadyVersusElementWake, FarWakeAxialInductionOverKappaAndLift) {
  std::printf("kappa_0  C_L  lambda_0  paper T exact (fit, Gaunaa)   loops (/T, /T per Gamma)  dipoles (/loops)\n");
  double worst_loops = 0, worst_dipoles_small = 0, worst_dipoles = 0;
  for (double kappa0 : {0.05, 0.1, 0.2, 0.3})
    for (double cl : {0.3, 0.9, 1.5}) {
      const Comparison r = compare(kappa0, cl);
      const double gamma_ratio = std::sqrt(1 + 1 / (r.lambda0 * r.lambda0));
      const double loops = r.loops / r.steady_far, same_gamma = loops / gamma_ratio;
      const double dipoles = r.dipoles / r.loops;
      std::printf("%6.2f  %4.1f  %7.3f  %.5f (%.5f, %.5f)  %.5f (%5.3f, %5.3f)  %.5f (%5.3f)\n", kappa0, cl,
                  r.lambda0, r.steady_far, r.steady_fit, r.gaunaa, r.loops, loops, same_gamma, r.dipoles, dipoles);
      worst_loops = std::max(worst_loops, std::abs(same_gamma - 1));
      worst_dipoles = std::max(worst_dipoles, std::abs(dipoles - 1));
      if (kappa0 <= 0.1) worst_dipoles_small = std::max(worst_dipoles_small, std::abs(dipoles - 1));
    }
  std::printf("largest differences: loops against paper T (same Gamma) %.4f, dipoles against loops %.4f "
              "(kappa_0 <= 0.1: %.4f)\n",
              worst_loops, worst_dipoles, worst_dipoles_small);
  EXPECT_LT(worst_loops, 0.015);
  EXPECT_LT(worst_dipoles_small, 0.006);
  EXPECT_LT(worst_dipoles, 0.05);
}
