#pragma once
// Complete elliptic integrals of the first and second kind, K(m) and E(m), in
// the PARAMETER m = k^2 (as paper T writes them), for every m < 1, negative m
// included (paper T Eq. 36 needs m < 0), templated on the scalar type.
//
// Boost.Math's ellint_1(k) / ellint_2(k) take the MODULUS k and stop at
// |k| <= 1; mixing the two conventions is the classic bug. Here both come from
// the arithmetic-geometric mean,
//   K(m) = pi / (2 AGM(1, sqrt(1 - m))),
//   E(m) = K(m) (1 - sum_n 2^(n-1) c_n^2),  c_0^2 = m, c_(n+1) = (a_n - b_n) / 2,
// which needs no case split at m < 0 and differentiates exactly through the
// AD types (quadratic convergence of the values carries over to the
// derivatives; one extra iteration is taken after the values have settled).
// Tests compare against Boost with k = sqrt(m), and against the imaginary-
// modulus transformation for m < 0.

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "kitewake/core/dual.hpp"
#include "kitewake/core/error.hpp"

namespace kitewake::kernels {

template <class S>
struct EllipticKE {
  S K, E;
};

template <class S>
EllipticKE<S> elliptic_ke(const S& m) {
  using std::abs;
  using std::sqrt;
  const double mv = value_of(m);
  if (!(mv < 1.0) || !std::isfinite(mv))
    throw RunError("complete elliptic integrals: parameter m = " + std::to_string(mv) +
                   " is outside m < 1 (K diverges at m = 1)");
  S a = S(1.0), b = sqrt(1.0 - m);
  S c2 = m;         // c_n^2
  S sum = 0.5 * m;  // 2^(n-1) c_n^2 for n = 0
  double weight = 0.5;
  // Stop one iteration after a and b agree to a few ulps: later c_n are
  // rounding noise, and their weights 2^(n-1) would let the noise grow.
  bool settled = false;
  for (int it = 0; it < 40; ++it) {
    const S an = 0.5 * (a + b);
    const S bn = sqrt(a * b);
    const S cn = 0.5 * (a - b);
    weight *= 2.0;
    c2 = cn * cn;
    sum = sum + weight * c2;
    a = an;
    b = bn;
    if (settled) break;
    if (abs(value_of(a) - value_of(b)) <= 8e-16 * abs(value_of(a))) settled = true;
  }
  const S K = std::numbers::pi / (2.0 * a);
  return {K, K * (1.0 - sum)};
}

// Carlson's symmetric integrals R_F(x, y, z) and R_D(x, y, z) by the
// duplication theorem, templated (the iteration count is decided on values;
// the final series is differentiated exactly). Arguments must be >= 0 with at
// most one zero (R_D: z > 0).
template <class S>
S carlson_rf(S x, S y, S z) {
  using std::abs;
  using std::sqrt;
  for (int it = 0; it < 60; ++it) {
    const S sx = sqrt(x), sy = sqrt(y), sz = sqrt(z);
    const S lambda = sx * (sy + sz) + sy * sz;
    x = 0.25 * (x + lambda);
    y = 0.25 * (y + lambda);
    z = 0.25 * (z + lambda);
    const double mu = (value_of(x) + value_of(y) + value_of(z)) / 3.0;
    const double dev = std::max({std::abs(value_of(x) - mu), std::abs(value_of(y) - mu), std::abs(value_of(z) - mu)});
    if (dev <= 1e-4 * mu) break;  // the series below is then exact to ~1e-21
  }
  const S mu = (x + y + z) / 3.0;
  const S X = 1.0 - x / mu, Y = 1.0 - y / mu, Z = 1.0 - z / mu;
  const S e2 = X * Y - Z * Z, e3 = X * Y * Z;
  return (1.0 + (e2 / 24.0 - 0.1 - 3.0 * e3 / 44.0) * e2 + e3 / 14.0) / sqrt(mu);
}

template <class S>
S carlson_rd(S x, S y, S z) {
  using std::sqrt;
  S sum = S(0.0);
  double factor = 1.0;
  for (int it = 0; it < 60; ++it) {
    const S sx = sqrt(x), sy = sqrt(y), sz = sqrt(z);
    const S lambda = sx * (sy + sz) + sy * sz;
    sum = sum + factor / (sz * (z + lambda));
    factor *= 0.25;
    x = 0.25 * (x + lambda);
    y = 0.25 * (y + lambda);
    z = 0.25 * (z + lambda);
    const double mu = (value_of(x) + value_of(y) + 3.0 * value_of(z)) / 5.0;
    const double dev = std::max({std::abs(value_of(x) - mu), std::abs(value_of(y) - mu), std::abs(value_of(z) - mu)});
    if (dev <= 1e-4 * mu) break;
  }
  const S mu = (x + y + 3.0 * z) / 5.0;
  const S X = 1.0 - x / mu, Y = 1.0 - y / mu, Z = 1.0 - z / mu;
  const S ea = X * Y, eb = Z * Z, ec = ea - eb, ed = ea - 6.0 * eb, ee = ed + ec + ec;
  const S series = 1.0 + ed * (-3.0 / 14.0 + 9.0 / 88.0 * ed - 4.5 / 26.0 * Z * ee) +
                   Z * (ee / 6.0 + Z * (-9.0 / 22.0 * ec + 3.0 / 26.0 * Z * ea));
  return 3.0 * sum + factor * series / (mu * sqrt(mu));
}

// Incomplete elliptic integrals F(phi | m) and E(phi | m), parameter m, any
// real phi (reduced by F(phi + k pi) = F(phi) + 2 k K), for m sin^2 phi < 1;
// negative m included (paper T Eq. 18 has m = 4 (eta - 1) / eta^2 < 0).
template <class S>
EllipticKE<S> incomplete_elliptic_fe(const S& phi, const S& m) {
  using std::cos;
  using std::sin;
  const double k = std::round(value_of(phi) / std::numbers::pi);
  const S p = phi - k * std::numbers::pi;  // |p| <= pi/2
  const S sn = sin(p), cs = cos(p);
  const S s2 = sn * sn;
  const S y = 1.0 - m * s2;
  if (!(value_of(y) > 0))
    throw RunError("incomplete elliptic integrals: 1 - m sin^2(phi) = " + std::to_string(value_of(y)) +
                   " is not positive (m = " + std::to_string(value_of(m)) + ")");
  const S rf = carlson_rf(cs * cs, y, S(1.0));
  const S rd = carlson_rd(cs * cs, y, S(1.0));
  S F = sn * rf;
  S E = sn * rf - (m / 3.0) * sn * s2 * rd;
  if (k != 0.0) {
    const auto complete = elliptic_ke(m);
    F = F + (2.0 * k) * complete.K;
    E = E + (2.0 * k) * complete.E;
  }
  return {F, E};  // K field holds F(phi|m), E field E(phi|m)
}

}  // namespace kitewake::kernels
