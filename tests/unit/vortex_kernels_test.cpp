// Vortex kernels against closed forms, limits and convergence orders.
#include <gtest/gtest.h>

#include <boost/math/special_functions/ellint_1.hpp>
#include <boost/math/special_functions/ellint_2.hpp>
#include <cmath>
#include <numbers>

#include "kitewake/kernels/biot_savart.hpp"
#include "kitewake/kernels/elliptic.hpp"
#include "kitewake/kernels/half_ring.hpp"
#include "kitewake/kernels/vortex_dipole.hpp"
#include "kitewake/kernels/vortex_loop.hpp"
#include "kitewake/kernels/vortex_ring.hpp"
#include "kitewake/testing/derivative_check.hpp"

using namespace kitewake;
using namespace kitewake::kernels;
using V = Vec3<double>;
constexpr double pi = std::numbers::pi;

namespace {
V unit(V v) { return v / norm(v); }

// An element with a generic orientation: e_n, e_c orthonormal, e_b = e_n x e_c.
WakeElement<double> element(double gamma = 30.0, double width = 35.0) {
  const V n = unit({0.2, -0.3, 0.93});
  const V c = unit(cross(n, V{0.4, 1.0, -0.2}));
  return {{5.0, -3.0, 120.0}, gamma, n, c, width};
}

double rel(const V& a, const V& b) { return norm(a - b) / norm(b); }
}  // namespace

TEST(BiotSavart, SemiInfiniteFilamentOnThePerpendicularThroughItsStartIsGammaOver4PiH) {
  const V a{1, 2, 3}, e = unit({1, 1, 0});
  const double h = 2.5, gamma = 7;
  const V side = unit(cross(e, V{0, 0, 1}));
  const V u = semi_infinite_filament_velocity(a + side * h, a, e, gamma);
  EXPECT_NEAR(norm(u), gamma / (4 * pi * h), 1e-15);
  EXPECT_NEAR(dot(unit(u), unit(cross(e, side))), 1.0, 1e-14);  // right-handed about e
}

TEST(BiotSavart, FiniteFilamentClosedFormAndInfiniteLineLimit) {
  // Symmetric filament of length l at distance h: Gamma/(4 pi h) * 2 (l/2) / sqrt(h^2 + l^2/4).
  const double gamma = 3, h = 2, l = 10;
  const V a{-l / 2, 0, 0}, b{l / 2, 0, 0}, q{0, h, 0};
  const V u = filament_velocity(q, a, b, gamma);
  EXPECT_NEAR(u.z, gamma / (4 * pi * h) * l / std::sqrt(h * h + l * l / 4), 1e-15);
  EXPECT_EQ(u.x, 0);
  const V far = filament_velocity(q, V{-1e7, 0, 0}, V{1e7, 0, 0}, gamma);
  EXPECT_NEAR(far.z, gamma / (2 * pi * h), 1e-12);  // the infinite line
}

TEST(BiotSavart, RegularizedInfiniteLineIsGammaHOver2PiHSquaredPlusDeltaSquared) {
  // The algebraic core (h^2 -> h^2 + delta^2) of a straight line: two
  // opposite semi-infinite filaments from one point give the infinite line,
  // Gamma h / (2 pi (h^2 + delta^2)), inside the core (h < delta), at its
  // edge and outside, and zero on the line itself (also at the filaments'
  // common start, where the unregularized kernel's direction is undefined);
  // a finite symmetric filament of length l gives that times
  // (l/2) / sqrt(h^2 + l^2/4).
  const double gamma = 3, delta = 4.5, l = 300;
  const V e = unit({0.3, -0.8, 0.5}), p{10, -20, 130}, side = unit(cross(e, V{0, 0, 1}));
  const V along = unit(cross(e, side));
  for (double h : {0.0, 0.5, 2.0, 4.5, 9.0, 40.0}) {
    const V q = p + side * h;
    const double line = gamma * h / (2 * pi * (h * h + delta * delta));
    const V semi = semi_infinite_filament_velocity(q, p, e, gamma, delta) +
                   semi_infinite_filament_velocity(q, p, e * -1.0, -gamma, delta);
    const V finite = filament_velocity(q, p - e * (l / 2), p + e * (l / 2), gamma, delta);
    EXPECT_NEAR(dot(semi, along), line, 1e-15) << "h = " << h;
    EXPECT_NEAR(dot(finite, along), line * (l / 2) / std::sqrt(h * h + l * l / 4), 1e-15) << "h = " << h;
    EXPECT_NEAR(norm(semi - along * dot(semi, along)), 0.0, 1e-15);
    EXPECT_NEAR(norm(finite - along * dot(finite, along)), 0.0, 1e-15);
  }
  // At a filament's end point with a core: zero, not NaN.
  for (const V& u : {filament_velocity(p, p, p + e, gamma, delta), filament_velocity(p + e, p, p + e, gamma, delta),
                     filament_velocity_derivative(p, p, p + e, gamma, side, delta)})
    EXPECT_EQ(norm(u), 0.0);
}

TEST(BiotSavart, OnTheFilamentLineTheDocumentedValueIsZeroNotNaN) {
  const V a{0, 0, 0}, b{1, 0, 0};
  for (const V& q : {V{0.5, 0, 0}, V{2, 0, 0}, V{0, 0, 0}, V{1, 0, 0}}) {
    const V u = filament_velocity(q, a, b, 1.0);
    EXPECT_EQ(u.x, 0);
    EXPECT_EQ(u.y, 0);
    EXPECT_EQ(u.z, 0);
    const V s = semi_infinite_filament_velocity(q, a, V{1, 0, 0}, 1.0);
    EXPECT_EQ(norm(s), 0);
  }
  // With a core radius the velocity is finite and smooth through the line.
  const V u = filament_velocity(V{0.5, 1e-9, 0}, a, b, 1.0, 0.1);
  EXPECT_TRUE(std::isfinite(u.z));
  EXPECT_LT(std::abs(u.z), 1e-6);
}

TEST(BiotSavart, DirectionalDerivativeMatchesTheGradientByDuals) {
  // The closed-form (t . grad) of the filament velocity against Dual1.
  const V a{-3, 1, 0}, b{4, 2, 1}, q{0.5, 5, -2}, t = unit({0.3, -0.5, 0.8});
  const V closed = filament_velocity_derivative(q, a, b, 2.0, t);
  Vec3<Dual1> qd{Dual1(q.x), Dual1(q.y), Dual1(q.z)};
  qd.x.d[0] = t.x, qd.y.d[0] = t.y, qd.z.d[0] = t.z;
  const auto u = filament_velocity(qd, vec3_cast<Dual1>(a), vec3_cast<Dual1>(b), Dual1(2.0));
  EXPECT_NEAR(closed.x, u.x.d[0], 1e-15);
  EXPECT_NEAR(closed.y, u.y.d[0], 1e-15);
  EXPECT_NEAR(closed.z, u.z.d[0], 1e-15);
}

TEST(VortexLoop, RectangularLoopOnItsAxisMatchesTheClosedForm) {
  // Half-sides a (chord) and b (span), axial distance z:
  // u = Gamma a b / (pi sqrt(a^2 + b^2 + z^2)) (1/(a^2 + z^2) + 1/(b^2 + z^2)),
  // along the loop's right-hand normal, which is -e_n.
  const auto e = element(12.0, 20.0);
  const double ds = 6, a = ds / 2, b = e.width / 2;
  for (double z : {0.0, 3.0, -7.0, 40.0}) {
    const V u = rectangular_loop_velocity(e.position + e.normal * z, e, ds);
    const double expected = e.circulation * a * b / (pi * std::sqrt(a * a + b * b + z * z)) *
                            (1 / (a * a + z * z) + 1 / (b * b + z * z));
    EXPECT_NEAR(dot(u, e.normal), -expected, 1e-13 * expected) << "z = " << z;
    EXPECT_NEAR(norm(u - e.normal * dot(u, e.normal)), 0.0, 1e-13 * expected);
  }
}

TEST(VortexLoop, ElementIsTheFiniteLoopPerWidthWithSecondOrderConvergence) {
  const auto e = element();
  const V q = e.position + V{20, -45, 33};
  const V exact = loop_element_velocity(q, e);
  double previous = 0;
  for (double ds : {4.0, 2.0, 1.0, 0.5}) {
    const double err = rel(rectangular_loop_velocity(q, e, ds) / ds, exact);
    if (previous > 0) {
      EXPECT_NEAR(previous / err, 4.0, 0.05) << "ds = " << ds;  // O(ds^2)
    }
    previous = err;
  }
  EXPECT_LT(previous, 1e-4);
}

TEST(VortexLoop, CoredElementIsTheCoredFiniteLoopPerWidthWithSecondOrderConvergence) {
  // With a core radius (4.5 m, as the paper scenarios) the closed-form
  // element (Eq. 23 regularized) is still the limit of the regularized finite
  // rectangle (Eq. A1-A10 with h^2 + delta^2) per chordwise length: at points
  // inside the core of a trailing filament, at its edge and well outside.
  const auto e = element();
  const double core = 4.5;
  const V eb = cross(e.normal, e.chord);
  for (const V& q : {e.position + eb * (e.width / 2) + e.normal * 1.0 + e.chord * 3.0,
                     e.position + eb * (-e.width / 2) + e.normal * -4.5, e.position + V{20, -45, 33}}) {
    const V exact = loop_element_velocity(q, e, core);
    double previous = 0;
    for (double ds : {0.4, 0.2, 0.1, 0.05}) {
      const double err = rel(rectangular_loop_velocity(q, e, ds, core) / ds, exact);
      if (previous > 0) {
        EXPECT_NEAR(previous / err, 4.0, 0.1) << "ds = " << ds;
      }
      previous = err;
    }
    EXPECT_LT(previous, 2e-4);
  }
  const V inside = e.position + eb * (e.width / 2) + e.normal * 1.0 + e.chord * 3.0;
  EXPECT_GT(rel(loop_element_velocity(inside, e, 0.0), loop_element_velocity(inside, e, core)), 0.5)
      << "the point is not inside the core";
}

TEST(VortexDipole, CoredElementIsThePotentialFieldOfTheRegularizedDipole) {
  // u = -1/(4 pi) grad (m . r / (|r|^2 + delta^2)^(3/2)) (the Rosenhead-Moore
  // regularization): at the element centre -m / (4 pi delta^3); an
  // irrotational field (its Jacobian is symmetric); far away the plain dipole
  // with relative error O((delta/r)^2).
  const auto e = element();
  const double delta = 4.5;
  const V m = e.normal * (-e.circulation * e.width);
  const V centre = dipole_element_velocity(e.position, e, delta);
  EXPECT_LT(norm(centre + m / (4 * pi * delta * delta * delta)), 1e-15 * norm(m));
  const V q = e.position + V{3, -2, 1.5};
  Vec3<Dual1> qd{Dual1(q.x), Dual1(q.y), Dual1(q.z)};
  qd.x.d[0] = qd.y.d[1] = qd.z.d[2] = 1.0;
  WakeElement<Dual1> ed{vec3_cast<Dual1>(e.position), Dual1(e.circulation), vec3_cast<Dual1>(e.normal),
                        vec3_cast<Dual1>(e.chord), Dual1(e.width)};
  const auto u = dipole_element_velocity(qd, ed, delta);
  const Dual1* c[3] = {&u.x, &u.y, &u.z};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(c[i]->d[j], c[j]->d[i], 1e-13 * std::abs(c[0]->d[0])) << i << j;
  double previous = 0;
  for (double r : {100.0, 200.0, 400.0}) {
    const V far = e.position + unit({0.4, 0.7, -0.2}) * r;
    const double err = rel(dipole_element_velocity(far, e, delta), dipole_element_velocity(far, e, 0.0));
    if (previous > 0) {
      EXPECT_NEAR(previous / err, 4.0, 0.05) << "r = " << r;
    }
    previous = err;
  }
}

TEST(VortexLoop, ElementApproachesTheDipoleWithRelativeErrorOfOrderWidthOverDistanceSquared) {
  const auto e = element();
  const V dir = unit({0.7, -0.2, 0.5});
  double previous = 0;
  for (double r : {10.0, 20.0, 40.0, 80.0}) {
    const V q = e.position + dir * (r * e.width);
    const double err = rel(loop_element_velocity(q, e), dipole_element_velocity(q, e));
    if (previous > 0) {
      EXPECT_NEAR(previous / err, 4.0, 0.1) << "r = " << r << " b";
    }
    previous = err;
  }
  EXPECT_LT(previous, 1e-4);
}

namespace {
// Integral of f(s) over [s0, inf) by the map s = s0 + L t / (1 - t) and
// composite Gauss-Legendre on t in [0, 1).
template <class F>
V integrate_to_infinity(F f, double s0, double L) {
  static const double x[5] = {-0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831,
                              0.9061798459386640};
  static const double w[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889,
                              0.4786286704993665, 0.2369268850561891};
  V sum{};
  const int panels = 4000;
  for (int p = 0; p < panels; ++p) {
    const double t0 = double(p) / panels, t1 = double(p + 1) / panels;
    for (int k = 0; k < 5; ++k) {
      const double t = 0.5 * (t0 + t1) + 0.5 * (t1 - t0) * x[k];
      const double s = s0 + L * t / (1 - t), jac = L / ((1 - t) * (1 - t));
      sum += f(s) * (w[k] * 0.5 * (t1 - t0) * jac);
    }
  }
  return sum;
}

// The horseshoe left by a straight wake of constant circulation starting at
// chord distance s0 behind q_v: bound filament (-w/2 -> +w/2 along e_b) and
// two semi-infinite trailing filaments along +e_c (+Gamma at +w/2, -Gamma at -w/2).
V horseshoe(const V& q, const WakeElement<double>& e, double s0) {
  const V eb = cross(e.normal, e.chord);
  const V a = e.position + e.chord * s0 - eb * (e.width / 2), b = e.position + e.chord * s0 + eb * (e.width / 2);
  return filament_velocity(q, a, b, e.circulation) +
         semi_infinite_filament_velocity(q, b, e.chord, e.circulation) +
         semi_infinite_filament_velocity(q, a, e.chord, -e.circulation);
}
}  // namespace

TEST(VortexLoop, StraightSteadyWakeFromTIsTheSemiInfiniteHorseshoeBehindTheWing) {
  // Straight steady flight: elements shed at the wing q_v and carried along e_c
  // with |u_a|; the continuous loop wake from tau = T to infinity is the
  // horseshoe whose bound segment lies |u_a| T behind the wing.
  const auto e = element(25.0, 35.0);
  const double airspeed = 60, T = 0.4, s0 = airspeed * T;
  for (const V& q : {e.position, e.position + V{3, 10, -4}, e.position + e.chord * (s0 + 30) + V{0, 5, 12}}) {
    const V wake = integrate_to_infinity(
        [&](double s) {
          WakeElement<double> es = e;
          es.position = e.position + e.chord * s;
          return loop_element_velocity(q, es);
        },
        s0, 50.0);
    const V expected = horseshoe(q, e, s0);
    EXPECT_LT(rel(wake, expected), 1e-8) << "at " << q.x << ", " << q.y << ", " << q.z;
  }
  // A lifting wing's wake induces downwash (against the lift, -e_n) between its
  // tips: far behind the front the two trailing filaments are infinite lines
  // at w/2 on either side, 2 Gamma / (pi w) downwards.
  const V deep = e.position + e.chord * (s0 + 5000.0);
  EXPECT_NEAR(dot(horseshoe(deep, e, s0), e.normal), -2 * e.circulation / (pi * e.width), 1e-4);
  EXPECT_LT(dot(horseshoe(e.position + e.chord * (s0 + 40.0), e, s0), e.normal), 0.0);
  // Ahead of the front, at the wing itself, the cut wake's front filament
  // dominates: the far wake alone gives upwash there (the near wake's
  // downwash is the induced-drag term, paper B Eq. 14).
  EXPECT_GT(dot(horseshoe(e.position, e, s0), e.normal), 0.0);
}

TEST(VortexDipole, TrailingDipoleWakeIsTheFarFieldOfTheLoopWake) {
  // With the moment -Gamma w e_n (not Eq. 25's +e_n) the dipole wake agrees
  // with the loop wake: at the wing, 24 m ahead of the cut wake, in sign and
  // within 15 %; far away to 0.2 %. With +e_n every sign would be reversed.
  const auto e = element(25.0, 35.0);
  const V wake = integrate_to_infinity(
      [&](double s) {
        WakeElement<double> es = e;
        es.position = e.position + e.chord * s;
        return dipole_element_velocity(e.position, es);
      },
      24.0, 50.0);
  const V loops = horseshoe(e.position, e, 24.0);
  EXPECT_GT(dot(wake, e.normal) / dot(loops, e.normal), 0.85);
  EXPECT_LT(dot(wake, e.normal) / dot(loops, e.normal), 1.15);
  const V q = e.position + e.chord * -400.0;
  const V dip = integrate_to_infinity(
      [&](double s) {
        WakeElement<double> es = e;
        es.position = e.position + e.chord * s;
        return dipole_element_velocity(q, es);
      },
      24.0, 50.0);
  EXPECT_LT(rel(dip, horseshoe(q, e, 24.0)), 2e-3);
}

TEST(Elliptic, AgreesWithBoostInTheModulusConvention) {
  for (double m : {0.0, 1e-8, 0.1, 0.5, 0.9, 0.999, 0.999999}) {
    const auto ke = elliptic_ke(m);
    const double k = std::sqrt(m);
    // Rounding k = sqrt(m) perturbs Boost's K by about eps m |dK/dm|, large near m = 1.
    const double dKdm = m > 0 ? (ke.E - (1 - m) * ke.K) / (2 * m * (1 - m)) : std::numbers::pi / 8;
    EXPECT_NEAR(ke.K, boost::math::ellint_1(k), 2e-15 * ke.K + 4e-16 * m * dKdm) << "m = " << m;
    EXPECT_NEAR(ke.E, boost::math::ellint_2(k), 2e-15) << "m = " << m;
  }
}

TEST(Elliptic, NegativeParameterMatchesTheImaginaryModulusTransformation) {
  // K(m) = K(m/(m-1)) / sqrt(1-m),  E(m) = sqrt(1-m) E(m/(m-1)),  for m < 0.
  for (double m : {-0.01, -0.5, -3.0, -40.0}) {
    const auto ke = elliptic_ke(m);
    const double k = std::sqrt(m / (m - 1));
    EXPECT_NEAR(ke.K, boost::math::ellint_1(k) / std::sqrt(1 - m), 1e-14 * ke.K) << m;
    EXPECT_NEAR(ke.E, std::sqrt(1 - m) * boost::math::ellint_2(k), 1e-14 * ke.E) << m;
  }
  EXPECT_THROW(elliptic_ke(1.0), RunError);
  EXPECT_THROW(elliptic_ke(std::nan("")), RunError);
}

TEST(Elliptic, DerivativesByDualsMatchTheClosedForms) {
  // dK/dm = (E - (1 - m) K) / (2 m (1 - m)),  dE/dm = (E - K) / (2 m).
  for (double m : {-2.0, 0.3, 0.8}) {
    Dual1 md(m);
    md.d[0] = 1;
    const auto ke = elliptic_ke(md);
    EXPECT_NEAR(ke.K.d[0], (ke.E.v - (1 - m) * ke.K.v) / (2 * m * (1 - m)), 1e-13) << m;
    EXPECT_NEAR(ke.E.d[0], (ke.E.v - ke.K.v) / (2 * m), 1e-13) << m;
  }
}

TEST(VortexRing, OnItsAxisMatchesGammaOver2RTimesTheAxialDecay) {
  const V c{1, 2, 3}, n = unit({0, 0.6, 0.8});
  const double R = 4, gamma = 5;
  for (double z : {0.0, 1.0, -3.0, 25.0}) {
    const V u = ring_velocity(c + n * z, c, n, R, gamma);
    EXPECT_NEAR(dot(u, n), gamma / (2 * R) * std::pow(1 + z * z / (R * R), -1.5), 1e-15) << z;
    EXPECT_NEAR(norm(u - n * dot(u, n)), 0.0, 1e-15);
  }
}

TEST(VortexRing, OffAxisConvergesToThePolygonOfStraightFilaments) {
  // Independent: a regular N-gon of Biot-Savart filaments converges to the
  // ring as O(1/N^2).
  const V c{0, 0, 0}, n{0, 0, 1};
  const double R = 2, gamma = 3;
  const V q{1.3, 0.4, 0.7};
  const V u = ring_velocity(q, c, n, R, gamma);
  auto polygon = [&](int N) {
    V sum{};
    for (int i = 0; i < N; ++i) {
      const double t0 = 2 * pi * i / N, t1 = 2 * pi * (i + 1) / N;
      sum += filament_velocity(q, V{R * std::cos(t0), R * std::sin(t0), 0}, V{R * std::cos(t1), R * std::sin(t1), 0}, gamma);
    }
    return sum;
  };
  const double e1 = rel(polygon(400), u), e2 = rel(polygon(800), u);
  EXPECT_NEAR(e1 / e2, 4.0, 0.05);
  EXPECT_LT(e2, 1e-4);
  EXPECT_THROW(ring_velocity(V{2, 0, 0}, c, n, R, gamma), RunError);
}

namespace {
// Composite Gauss-Legendre (5 points) of a scalar function.
template <class F>
double gauss(F f, double a, double b, int panels = 2000) {
  static const double x[5] = {-0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831,
                              0.9061798459386640};
  static const double w[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889,
                              0.4786286704993665, 0.2369268850561891};
  double sum = 0;
  for (int p = 0; p < panels; ++p) {
    const double a0 = a + (b - a) * p / panels, a1 = a + (b - a) * (p + 1) / panels;
    for (int k = 0; k < 5; ++k) sum += w[k] * 0.5 * (a1 - a0) * f(0.5 * (a0 + a1) + 0.5 * (a1 - a0) * x[k]);
  }
  return sum;
}
}  // namespace

TEST(Elliptic, IncompleteIntegralsAgreeWithBoostAndWithTheirDefiningIntegrals) {
  for (double m : {0.0, 0.3, 0.9}) {
    for (double phi : {0.2, 1.0, 1.5, 2.5, -0.7}) {
      const auto fe = incomplete_elliptic_fe(phi, m);
      EXPECT_NEAR(fe.K, boost::math::ellint_1(std::sqrt(m), phi), 1e-14) << m << " " << phi;
      EXPECT_NEAR(fe.E, boost::math::ellint_2(std::sqrt(m), phi), 1e-14) << m << " " << phi;
    }
  }
  for (double m : {-0.5, -30.0, -4000.0}) {  // paper T: m = 4 (eta - 1) / eta^2 < 0
    for (double phi : {0.4, 1.5707963, 1.9}) {
      const auto fe = incomplete_elliptic_fe(phi, m);
      const double F = gauss([&](double t) { return 1 / std::sqrt(1 - m * std::sin(t) * std::sin(t)); }, 0, phi);
      const double E = gauss([&](double t) { return std::sqrt(1 - m * std::sin(t) * std::sin(t)); }, 0, phi);
      EXPECT_NEAR(fe.K, F, 1e-12 * std::abs(F)) << m << " " << phi;
      EXPECT_NEAR(fe.E, E, 1e-12 * std::abs(E)) << m << " " << phi;
    }
  }
}

TEST(HalfRing, ShapeFactorClosedFormMatchesTheIntegralOfPaperTEq17) {
  // Paper T Eq. 18 against direct numerical integration of Eq. 17.
  for (double eta : {-2.0, -0.3, -0.05, 0.04, 0.4, 0.8}) {
    for (double th : {0.0, 0.1, -0.1, 0.5}) {
      const double direct = gauss(
          [&](double t) {
            const double c = std::cos(t - th);
            return eta * (1 - eta) * (c - (1 - eta)) / std::pow(1 - 2 * (1 - eta) * c + (1 - eta) * (1 - eta), 1.5);
          },
          0, pi, 20000);
      EXPECT_NEAR(half_ring_shape_factor(eta, th), direct, 1e-9 * std::max(1.0, std::abs(direct)))
          << "eta " << eta << " theta_j " << th;
    }
  }
  EXPECT_THROW(half_ring_shape_factor(0.0, 0.0), RunError);
  EXPECT_THROW(half_ring_shape_factor(1.0, 0.0), RunError);
}

TEST(HalfRing, AxialVelocityMatchesAPolygonOfStraightFilaments) {
  // The half ring from angle 0 to pi, right-handed about +z, by Biot-Savart
  // segments (independent of the elliptic closed form).
  const double Rf = 30, gamma = 12;
  auto polygon_n = [&](const V& q, int N) {
    V sum{};
    for (int i = 0; i < N; ++i) {
      const double t0 = pi * i / N, t1 = pi * (i + 1) / N;
      sum += filament_velocity(q, V{Rf * std::cos(t0), Rf * std::sin(t0), 0}, V{Rf * std::cos(t1), Rf * std::sin(t1), 0}, gamma);
    }
    return sum;
  };
  // The chords converge as O(1/N^2): one Richardson step removes that term.
  auto polygon = [&](const V& q) {
    const V a = polygon_n(q, 2000), b = polygon_n(q, 4000);
    return b + (b - a) / 3.0;
  };
  for (double Rj : {20.0, 29.0, 33.0, 60.0}) {
    for (double th : {0.0, 0.2, -0.15}) {
      const V q{Rj * std::cos(th), Rj * std::sin(th), 0};
      const double w = half_ring_axial_velocity(gamma, Rf, Rj, th);
      EXPECT_NEAR(w, polygon(q).z, 2e-6 * std::abs(w) + 1e-9) << "R_j " << Rj << " theta_j " << th;
    }
  }
}

namespace {
struct EllipticFn {
  template <class S>
  std::vector<S> operator()(std::span<const S> x) const {
    const auto c = elliptic_ke(x[0]);
    const auto i = incomplete_elliptic_fe(x[1], x[0]);
    return {c.K, c.E, i.K, i.E};
  }
};
struct HalfRingFn {
  template <class S>
  std::vector<S> operator()(std::span<const S> x) const {
    return {half_ring_shape_factor(x[0], x[1]), half_ring_axial_velocity(x[2], x[3], x[4], x[1])};
  }
};
struct RingFn {
  template <class S>
  std::vector<S> operator()(std::span<const S> x) const {
    const auto u = ring_velocity(Vec3<S>{x[0], x[1], x[2]}, Vec3<S>{x[3], x[4], x[5]}, Vec3<S>{S(0.0), S(0.6), S(0.8)},
                                 x[6], x[7]);
    return {u.x, u.y, u.z};
  }
};
}  // namespace

TEST(KernelDerivatives, EllipticHalfRingAndRingAgreeAcrossScalarTypesAndWithFiniteDifferences) {
  using kitewake::testing::check_derivatives;
  for (const std::vector<double>& x : {std::vector<double>{0.4, 0.9}, {-3.0, 1.2}, {-200.0, 1.7}}) {
    const auto r = check_derivatives(EllipticFn{}, x);
    EXPECT_TRUE(r.ok()) << r.failures.front();
  }
  for (const std::vector<double>& x : {std::vector<double>{-0.2, 0.1, 12, 30, 25}, {0.3, -0.05, 5, 20, 28.6}}) {
    const auto r = check_derivatives(HalfRingFn{}, x);
    EXPECT_TRUE(r.ok()) << r.failures.front();
  }
  const auto r = check_derivatives(RingFn{}, {1.3, 0.4, 0.7, 0.1, -0.2, 0.05, 2.0, 3.0});
  EXPECT_TRUE(r.ok()) << r.failures.front();
}
