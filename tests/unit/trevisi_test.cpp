// Paper T (steady vortex wake) against its own defining equations, the ring
// kernel and numerical integration; fit errors asserted as measured.
#include <gtest/gtest.h>

#include <cmath>

#include "kitewake/kernels/half_ring.hpp"
#include "kitewake/kernels/trevisi_lifting_line.hpp"
#include "kitewake/kernels/trevisi_wake.hpp"
#include "kitewake/kernels/vortex_ring.hpp"

using namespace kitewake;
using namespace kitewake::kernels;
using namespace kitewake::kernels::trevisi;

TEST(TrevisiNearWake, Eq19And20ApproachEq18ForSmallThetaAndEta) {
  // At theta_j = 0 Eq. 19 is Eq. 18 exactly; the linearizations lose
  // accuracy as theta_j and eta grow (measured errors asserted).
  for (double eta : {-0.1, -0.02, 0.02, 0.1}) EXPECT_NEAR(near_shape_factor_linear_theta(eta, 0.0), half_ring_shape_factor(eta, 0.0), 1e-13);
  for (double eta : {-0.02, 0.02}) {
    EXPECT_NEAR(near_shape_factor_linear(eta, 0.0), half_ring_shape_factor(eta, 0.0), 1.1e-3);
    EXPECT_NEAR(near_shape_factor_linear_theta(eta, 0.02), half_ring_shape_factor(eta, 0.02), 9e-3);
  }
  EXPECT_NEAR(near_shape_factor_linear(0.1, 0.0), half_ring_shape_factor(0.1, 0.0), 7.7e-3);
  // The error shrinks with eta: Eq. 20 is first order in eta (with eta ln eta).
  EXPECT_LT(std::abs(near_shape_factor_linear(0.01, 0.0) - half_ring_shape_factor(0.01, 0.0)),
            std::abs(near_shape_factor_linear(0.1, 0.0) - half_ring_shape_factor(0.1, 0.0)) / 10);
}

TEST(TrevisiNearWake, Eq31FitsTheNumericalIntegralOfEq30) {
  // Paper T's Fig. 5 integrates Eq. 30 with Eq. 20; kappa_0 = 0.15 as in Sect. 5.
  double worst_linear = 0, worst_exact = 0;
  for (int i = -9; i <= 9; ++i) {
    const double eta_j = 0.15 * i / 10.0;
    worst_linear = std::max(worst_linear, std::abs(near_induction_fit(eta_j, 0.15) - near_induction_numeric(eta_j, 0.15, NearShape::linear)));
    worst_exact = std::max(worst_exact, std::abs(near_induction_fit(eta_j, 0.15) - near_induction_numeric(eta_j, 0.15, NearShape::exact)));
  }
  EXPECT_LT(worst_linear, 2.1e-3);  // measured 2.0e-3 (of w_par)
  EXPECT_LT(worst_exact, 5.3e-3);   // measured 5.2e-3
  // Straight filaments and no curvature correction: the straight wing's uniform downwash at kappa_0 -> 0.
  EXPECT_NEAR(near_induction_numeric(0.0, 1e-4, NearShape::straight), 1.0, 1e-8);
}

TEST(TrevisiFarWake, RingShapeFactorsAreTheRingKernel) {
  // Eq. 36 and A5: -Gamma/(4 pi DR) Upsilon is the axial / radial velocity of
  // a ring of radius R_0 (1 - eta_0) a distance R_0 s downstream, at R_0.
  const double R0 = 100, gamma = 1;
  for (double eta0 : {-0.15, 0.08}) {
    for (double s : {0.3, 1.1, 4.0}) {
      const auto u = ring_velocity(Vec3<double>{R0, 0, 0}, Vec3<double>{0, 0, -R0 * s}, Vec3<double>{0, 0, 1},
                                   R0 * (1 - eta0), gamma);
      const double k = -gamma / (4 * pi * R0 * eta0);
      EXPECT_NEAR(u.z, k * ring_axial_shape_factor(eta0, s), 1e-15) << eta0 << " " << s;
      EXPECT_NEAR(u.x, k * ring_radial_shape_factor(eta0, s), 1e-15) << eta0 << " " << s;
    }
  }
}

TEST(TrevisiFarWake, CascadeSumsAgreeWithBruteForceSummation) {
  for (double lambda0 : {5.0, 20.0}) {
    for (double eta_v : {0.05, 0.2}) {
      double axial = 0, radial = 0;
      for (int k = 1; k < 200000; ++k) {
        const double s = 2 * pi * k / lambda0;
        axial += ring_axial_shape_factor(-eta_v, s) + ring_axial_shape_factor(eta_v, s);
        radial += ring_radial_shape_factor(-eta_v, s) + ring_radial_shape_factor(eta_v, s);
      }
      EXPECT_NEAR(far_axial_sum_exact(eta_v, lambda0), axial, 2e-7 * axial);
      EXPECT_NEAR(far_radial_sum_exact(eta_v, lambda0), radial, 2e-7 * radial);
    }
  }
}

TEST(TrevisiFarWake, FitsEq38AndA7ErrorsAsMeasured) {
  // The fits are approximations; the largest relative errors we measured:
  // within 12 % for lambda_0 in [20, 60] and eta_v in [0.10, 0.20], and up to
  // 92 % (axial) at lambda_0 = 10, eta_v = 0.05 (docs/validation.md).
  double worst_axial = 0, worst_radial = 0;
  for (double lambda0 : {20.0, 30.0, 40.0, 60.0}) {
    for (double eta_v : {0.10, 0.15, 0.20}) {
      worst_axial = std::max(worst_axial, std::abs(far_axial_sum_fit(eta_v, lambda0) / far_axial_sum_exact(eta_v, lambda0) - 1));
      worst_radial = std::max(worst_radial, std::abs(far_radial_sum_fit(eta_v, lambda0) / far_radial_sum_exact(eta_v, lambda0) - 1));
    }
  }
  EXPECT_LT(worst_axial, 0.117);
  EXPECT_GT(worst_axial, 0.110);
  EXPECT_LT(worst_radial, 0.109);
  EXPECT_GT(worst_radial, 0.100);
  EXPECT_NEAR(far_axial_sum_fit(0.05, 10.0) / far_axial_sum_exact(0.05, 10.0) - 1, 0.916, 0.005);
  // Eq. 39 is Eq. 37 with the fit and Gamma_0, y_v of an elliptic wing, to the rounding of 9/2.
  EXPECT_NEAR(far_axial_factor(0.15, 26.0, false) / (std::pow(0.15, pi / 2) * std::pow(26.0, 1.5) / (4 * pi)), 1.0, 5e-3);
}

TEST(TrevisiClosures, FixedPointsSatisfyTheirEquations) {
  const double ar = 20, cd0 = 0.05;
  for (double cl : {0.55, 1.3}) {
    for (bool exact : {false, true}) {
      const double k = 0.15, c = cl / (pi * ar);
      // Explicit (Eq. 45-46, 49): lambda_0 = lambda / (1 - a_z) with lambda = G.
      const auto e = explicit_closure(cl, k, ar, cd0, exact);
      EXPECT_NEAR(e.lambda0, e.glide_ratio / (1 - e.a_z), 1e-10 * e.lambda0);
      EXPECT_NEAR(e.lambda0, cl / cd0, 1e-12);
      // Implicit (Eq. 43, 46, 51, 52).
      const auto i = implicit_closure(cl, k, ar, cd0, exact);
      EXPECT_NEAR(1 / i.glide_ratio, cd0 / cl + c + c * far_axial_factor(k, i.lambda0, exact), 1e-12);
      EXPECT_NEAR(i.a_z, i.glide_ratio * c * (1 + far_axial_factor(k, i.lambda0, exact)), 1e-12);
      EXPECT_NEAR(i.lambda0, i.glide_ratio / std::sqrt((1 - i.a_z) * (1 - i.a_z) + i.a_r * i.a_r), 1e-10 * i.lambda0);
      // Gaunaa (Eq. 53).
      const auto g = gaunaa_model(cl, k, ar, cd0);
      const double d = 1 - 4 * g.glide_ratio * cl / (pi * pi * pi * ar);
      EXPECT_NEAR(1 / g.glide_ratio, cd0 / cl + c + c * k * k * g.glide_ratio * g.glide_ratio / (24 * d * d), 1e-12);
    }
  }
  // Momentum (Eq. 54).
  const double cl = 1.3, c = cl / (pi * 20), gk = cl / (0.05 + cl * c);
  const auto m = momentum_model(cl, 0.15, 20.0, 0.05);
  const double a = m.a_z - m.glide_ratio * c;
  EXPECT_NEAR(a / (1 - a), 0.15 / 4 * c * gk * gk, 1e-12);
}

TEST(TrevisiClosures, SmallKappaGivesTheStraightWingGlideRatio) {
  // kappa_0 -> 0: the far wake vanishes (as kappa_0^(pi/2)) and Eq. 49 is the
  // straight wing's G_0 || G^n.
  for (double cl : {0.5, 1.0, 1.5}) {
    const double straight0 = straight_glide_ratio(cl, 10.0, 0.02);
    const double e3 = straight0 - explicit_closure(cl, 1e-3, 10.0, 0.02, false).glide_ratio;
    const double e4 = straight0 - explicit_closure(cl, 1e-4, 10.0, 0.02, false).glide_ratio;
    EXPECT_NEAR(std::log10(e3 / e4), pi / 2, 1e-3);  // order pi/2, to the second-order term
    const double straight = straight_glide_ratio(cl, 10.0, 0.02);
    EXPECT_NEAR(explicit_closure(cl, 1e-7, 10.0, 0.02, false).glide_ratio, straight, 1e-6 * straight);
    EXPECT_NEAR(implicit_closure(cl, 1e-7, 10.0, 0.02, true).glide_ratio, straight, 1e-6 * straight);
    EXPECT_NEAR(gaunaa_model(cl, 1e-7, 10.0, 0.02).glide_ratio, straight, 1e-6 * straight);
    EXPECT_NEAR(momentum_model(cl, 1e-7, 10.0, 0.02).glide_ratio, straight, 1e-6 * straight);
  }
}

TEST(TrevisiClosures, BadOperatingPointsAreErrorsNotNaN) {
  EXPECT_THROW(implicit_closure(0.0, 0.15, 20.0, 0.05, false), RunError);
  EXPECT_THROW(implicit_closure(1.0, 1.2, 20.0, 0.05, false), RunError);
  EXPECT_THROW(gaunaa_model(-1.0, 0.15, 20.0, 0.05), RunError);
  ClosureOptions tight;
  tight.max_iterations = 1;
  try {
    implicit_closure(1.3, 0.15, 20.0, 0.05, false, tight);
    FAIL() << "no error";
  } catch (const RunError& e) {
    EXPECT_NE(std::string(e.what()).find("did not converge in 1 iterations (last relative change"), std::string::npos) << e.what();
  }
}

TEST(TrevisiClosures, AppendixBImplicitBelowGaunaa) {
  // Paper T App. B: the implicit closure underestimates QBlade's glide ratio
  // and the Gaunaa model overestimates it, so the first lies below the second
  // in every case of Fig. 15 and B1-B7 (for C_L above 0.4).
  for (double ar : {20.0, 10.0})
    for (double k : {0.15, 0.2})
      for (double cd0 : {0.05, 0.1})
        for (double cl = 0.45; cl <= 1.6; cl += 0.05)
          EXPECT_LT(implicit_closure(cl, k, ar, cd0, false).glide_ratio, gaunaa_model(cl, k, ar, cd0).glide_ratio)
              << "AR " << ar << " kappa0 " << k << " CD0 " << cd0 << " CL " << cl;
}

// At a given wing speed ratio (an orbit with its own force balance): the
// equilibrium is the special case lambda = G (identity), the straight wake
// the limit kappa_0 -> 0 (closed form), and the fixed point satisfies Eq. 45/51.
TEST(TrevisiAtSpeedRatio, EquilibriumIsTheCaseLambdaEqualsG) {
  const double ar = 20, cd0 = 0.1;  // paper T Fig. B1's case
  for (double cl : {0.5, 1.0, 1.5})
    for (double k0 : {0.05, 0.15, 0.3}) {
      for (bool implicit : {false, true})
        for (bool exact : {false, true}) {
          const auto eq = implicit ? implicit_closure(cl, k0, ar, cd0, exact) : explicit_closure(cl, k0, ar, cd0, exact);
          const auto at = closure_at_speed_ratio(cl, k0, ar, eq.glide_ratio, exact, implicit);
          EXPECT_NEAR(at.lambda0, eq.lambda0, 1e-9 * eq.lambda0) << cl << " " << k0 << " " << implicit << exact;
          EXPECT_NEAR(at.a_z, eq.a_z, 1e-11) << cl << " " << k0;
          EXPECT_NEAR(at.a_r, eq.a_r, 1e-11) << cl << " " << k0;
        }
      const auto g = gaunaa_model(cl, k0, ar, cd0);
      const auto ga = gaunaa_at_speed_ratio(cl, k0, ar, g.glide_ratio);
      EXPECT_NEAR(ga.a_z, g.a_z, 1e-11);
      EXPECT_NEAR(ga.lambda0, g.lambda0, 1e-9 * g.lambda0);
      const auto m = momentum_model(cl, k0, ar, cd0);
      const auto ma = momentum_at_speed_ratio(cl, k0, ar, m.glide_ratio);
      EXPECT_NEAR(ma.a_z, m.a_z, 1e-12);
      EXPECT_NEAR(ma.lambda0, m.lambda0, 1e-9 * m.lambda0);
    }
}

TEST(TrevisiAtSpeedRatio, StraightWakeLimitAndFixedPoint) {
  const double ar = 10, cl = 1.0, lambda = 5.0, c = cl / (pi * ar);
  // kappa_0 -> 0: no far wake, a_z = lambda c, lambda_0 = lambda / (1 - lambda c).
  const auto s = closure_at_speed_ratio(cl, 1e-6, ar, lambda, false, false);
  EXPECT_NEAR(s.a_z, lambda * c, 1e-8);
  EXPECT_NEAR(s.lambda0, lambda / (1 - lambda * c), 1e-6);
  // kappa_0 = 0.2: the implicit root satisfies Eq. 51 with Eq. 46 and 52.
  const auto r = closure_at_speed_ratio(cl, 0.2, ar, lambda, false, true);
  const double az = lambda * c * (1 + far_axial_factor(0.2, r.lambda0, false));
  const double arad = lambda * c * far_radial_factor(0.2, r.lambda0, false);
  EXPECT_NEAR(r.lambda0, lambda / std::sqrt((1 - az) * (1 - az) + arad * arad), 1e-11 * r.lambda0);
  EXPECT_GT(r.a_z, lambda * c);  // the far wake adds to the near wake's downwash
  EXPECT_THROW(closure_at_speed_ratio(cl, 0.2, ar, -1.0, false, true), RunError);
  EXPECT_THROW(momentum_at_speed_ratio(cl, 0.9, ar, 40.0), RunError);  // kappa_0 c lambda^2 >= 1
}
