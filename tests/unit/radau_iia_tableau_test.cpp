// The time integrator's Radau IIA tableau against the published method: a
// wrong or lower-order coefficient would still pass under step-doubling
// error control (it only costs steps), so the tableau is checked directly.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <complex>

#include "kitewake/ocp/radau.hpp"
#include "kitewake/sim/radau_iia_tableau.hpp"

using namespace kitewake;

namespace {
double b(const RadauIIATableau& t, int i) { return t.a[2][i]; }  // stiffly accurate: b is the last row
}  // namespace

TEST(RadauIIATableau, MatchesThePublishedCoefficients) {
  // Hairer & Wanner, Solving ODEs II, Table IV.5.6, evaluated to 16 digits.
  const RadauIIATableau t = radau_iia_tableau();
  const double c[3] = {0.1550510257216822, 0.6449489742783178, 1.0};
  const double a[3][3] = {{0.1968154772236604, -0.06553542585019839, 0.02377097434822015},
                          {0.3944243147390873, 0.2920734116652285, -0.04154875212599793},
                          {0.3764030627004673, 0.5124858261884216, 0.1111111111111111}};
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(t.c[i], c[i], 1e-15) << "c" << i + 1;
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(t.a[i][j], a[i][j], 1e-15) << "a" << i + 1 << j + 1;
  }
}

TEST(RadauIIATableau, SatisfiesTheOrderConditionsOfOrderFiveAndNotSix) {
  // Simplifying assumptions B(5), C(3), D(2) (Hairer & Wanner II, Sect. IV.5):
  // together they give order 5 = 2s - 1. B(6) must fail, or the method would
  // be Gauss (order 6) rather than Radau.
  const RadauIIATableau t = radau_iia_tableau();
  for (int k = 1; k <= 5; ++k) {
    double s = 0;
    for (int i = 0; i < 3; ++i) s += b(t, i) * std::pow(t.c[i], k - 1);
    EXPECT_NEAR(s, 1.0 / k, 1e-15) << "B(" << k << ")";
  }
  double s6 = 0;
  for (int i = 0; i < 3; ++i) s6 += b(t, i) * std::pow(t.c[i], 5);
  EXPECT_GT(std::abs(s6 - 1.0 / 6), 1e-4) << "B(6) holds: not a Radau method";
  for (int i = 0; i < 3; ++i)
    for (int k = 1; k <= 3; ++k) {
      double s = 0;
      for (int j = 0; j < 3; ++j) s += t.a[i][j] * std::pow(t.c[j], k - 1);
      EXPECT_NEAR(s, std::pow(t.c[i], k) / k, 1e-15) << "C(" << k << "), stage " << i + 1;
    }
  for (int j = 0; j < 3; ++j)
    for (int k = 1; k <= 2; ++k) {
      double s = 0;
      for (int i = 0; i < 3; ++i) s += b(t, i) * std::pow(t.c[i], k - 1) * t.a[i][j];
      EXPECT_NEAR(s, b(t, j) * (1 - std::pow(t.c[j], k)) / k, 1e-15) << "D(" << k << "), column " << j + 1;
    }
}

TEST(RadauIIATableau, AbscissaeAndWeightsAreTheRadauQuadrature) {
  // The collocation points of the OCP (roots of P_3(2t-1) - P_2(2t-1) found
  // by bisection, weights from the moments): an independent computation.
  const RadauIIATableau t = radau_iia_tableau();
  const RadauCollocation r = radau_collocation(3);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(t.c[i], r.points[i], 1e-14);
    EXPECT_NEAR(b(t, i), r.weights[i], 1e-14);
  }
}

TEST(RadauIIATableau, EigenvaluesOfTheInverseMatrixAreThoseOfRADAU5) {
  // RADAU5 (Hairer & Wanner's code) solves its Newton systems in the
  // eigenbasis of A^-1, with the eigenvalues gamma = 1/u1 and alpha +- i beta
  // it computes from closed forms in 81^(1/3) and 9^(1/3).
  const RadauIIATableau t = radau_iia_tableau();
  Eigen::Matrix3d A;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) A(i, j) = t.a[i][j];
  const Eigen::EigenSolver<Eigen::Matrix3d> es(A.inverse());
  std::vector<std::complex<double>> ev(es.eigenvalues().data(), es.eigenvalues().data() + 3);
  std::sort(ev.begin(), ev.end(), [](auto x, auto y) { return x.imag() < y.imag(); });
  const double cbrt81 = std::cbrt(81.0), cbrt9 = std::cbrt(9.0);
  const double u1 = (6 + cbrt81 - cbrt9) / 30, alpha = (12 - cbrt81 + cbrt9) / 60,
               beta = (cbrt81 + cbrt9) * std::sqrt(3.0) / 60, cno = alpha * alpha + beta * beta;
  EXPECT_NEAR(ev[1].real(), 1 / u1, 1e-13);  // 3.6378342527444957
  EXPECT_NEAR(ev[1].imag(), 0.0, 1e-13);
  EXPECT_NEAR(ev[2].real(), alpha / cno, 1e-13);  // 2.6810828736277521
  EXPECT_NEAR(ev[2].imag(), beta / cno, 1e-13);   // 3.0504301992474106
  EXPECT_NEAR(ev[0].imag(), -beta / cno, 1e-13);
}
