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

}  // namespace kitewake::kernels
