// The AD scalar types against closed-form derivatives.
#include <gtest/gtest.h>

#include <cmath>

#include "kitewake/core/scalar.hpp"
#include "kitewake/core/vec3.hpp"

using kitewake::Dual1;
using kitewake::Dual2;

namespace {
Dual1 var1(double x, int i) {
  Dual1 d(x);
  d.d[i] = 1.0;
  return d;
}
// x seeded in direction i for both orders: y.d[i].d[j] is the Hessian entry.
Dual2 var2(double x, int i) {
  kitewake::Dual1 inner(x);
  inner.d[i] = 1.0;
  Dual2 d(inner);
  d.d[i] = kitewake::Dual1(1.0);
  return d;
}
}  // namespace

TEST(Dual, ElementaryFunctionsMatchClosedFormDerivatives) {
  const double x = 0.7;
  const Dual1 X = var1(x, 0);
  EXPECT_DOUBLE_EQ(sin(X).d[0], std::cos(x));
  EXPECT_DOUBLE_EQ(cos(X).d[0], -std::sin(x));
  EXPECT_DOUBLE_EQ(exp(X).d[0], std::exp(x));
  EXPECT_DOUBLE_EQ(log(X).d[0], 1 / x);
  EXPECT_DOUBLE_EQ(sqrt(X).d[0], 0.5 / std::sqrt(x));
  EXPECT_DOUBLE_EQ(tan(X).d[0], 1 / (std::cos(x) * std::cos(x)));
  EXPECT_DOUBLE_EQ(atan(X).d[0], 1 / (1 + x * x));
  EXPECT_DOUBLE_EQ(asin(X).d[0], 1 / std::sqrt(1 - x * x));
  EXPECT_DOUBLE_EQ(acos(X).d[0], -1 / std::sqrt(1 - x * x));
  EXPECT_DOUBLE_EQ(tanh(X).d[0], 1 - std::tanh(x) * std::tanh(x));
  EXPECT_NEAR(pow(X, 2.5).d[0], 2.5 * std::pow(x, 1.5), 1e-15);
  EXPECT_DOUBLE_EQ((1.0 / X).d[0], -1 / (x * x));
  EXPECT_DOUBLE_EQ(abs(-X).d[0], 1.0);
}

TEST(Dual, ProductQuotientAndAtan2PartialDerivatives) {
  const double a = 1.3, b = -0.4;
  const Dual1 A = var1(a, 0), B = var1(b, 1);
  const Dual1 q = A / B;
  EXPECT_DOUBLE_EQ(q.d[0], 1 / b);
  EXPECT_DOUBLE_EQ(q.d[1], -a / (b * b));
  const Dual1 t = atan2(B, A);  // d/da atan2(b, a) = -b / r^2, d/db = a / r^2
  EXPECT_DOUBLE_EQ(t.d[0], -b / (a * a + b * b));
  EXPECT_DOUBLE_EQ(t.d[1], a / (a * a + b * b));
  const Dual1 p = pow(A, B);  // d/db a^b = a^b log a
  EXPECT_NEAR(p.d[1], std::pow(a, b) * std::log(a), 1e-15);
}

TEST(Dual, NestedDualGivesExactSecondDerivatives) {
  // f(x, y) = sin(x) y^3 + exp(x y): closed-form Hessian.
  const double x = 0.3, y = 1.7;
  const Dual2 X = var2(x, 0), Y = var2(y, 1);
  const Dual2 f = sin(X) * Y * Y * Y + exp(X * Y);
  const double e = std::exp(x * y);
  EXPECT_DOUBLE_EQ(f.v.v, std::sin(x) * y * y * y + e);
  EXPECT_NEAR(f.v.d[0], std::cos(x) * y * y * y + y * e, 1e-13);
  EXPECT_NEAR(f.d[1].v, 3 * std::sin(x) * y * y + x * e, 1e-13);
  EXPECT_NEAR(f.d[0].d[0], -std::sin(x) * y * y * y + y * y * e, 1e-13);
  EXPECT_NEAR(f.d[1].d[1], 6 * std::sin(x) * y + x * x * e, 1e-13);
  EXPECT_NEAR(f.d[0].d[1], 3 * std::cos(x) * y * y + e + x * y * e, 1e-13);
  EXPECT_NEAR(f.d[1].d[0], f.d[0].d[1], 1e-13);
}

TEST(Dual, VectorNormGradientIsTheUnitVector) {
  const kitewake::Vec3<Dual1> v{var1(3.0, 0), var1(-4.0, 1), var1(12.0, 2)};
  const Dual1 n = norm(v);
  EXPECT_DOUBLE_EQ(n.v, 13.0);
  EXPECT_DOUBLE_EQ(n.d[0], 3.0 / 13);
  EXPECT_DOUBLE_EQ(n.d[1], -4.0 / 13);
  EXPECT_DOUBLE_EQ(n.d[2], 12.0 / 13);
}

TEST(Dual, ComparisonsUseTheValueOnly) {
  Dual1 a = var1(1.0, 0), b(2.0);
  EXPECT_TRUE(a < b);
  EXPECT_TRUE(a < 1.5);
  EXPECT_FALSE(a > b);
  EXPECT_TRUE(kitewake::isfinite(a));
  a.d[3] = std::nan("");
  EXPECT_FALSE(kitewake::isfinite(a));
}
