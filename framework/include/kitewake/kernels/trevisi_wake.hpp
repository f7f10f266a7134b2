#pragma once
// The steady vortex-wake model of paper T (Trevisi et al. 2023) for a wing
// on a steady circular orbit, templated on the scalar type: near-wake shape
// factors, far-wake semi-infinite ring cascades (exact sums and fits),
// radial induction, and the glide-ratio closures.
//
// Notation (paper T App. C): kappa_0 = (b/2)/R_0, lambda_0 the normalized
// torsional parameter of the helical wake, eta_v = (pi/4) kappa_0 the radial
// position of the rolled-up tip vortices (y_v = (pi/8) b), c = C_L/(pi AR)
// the near-wake downwash angle of the straight wing.

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <type_traits>

#include "kitewake/core/error.hpp"
#include "kitewake/kernels/elliptic.hpp"
#include "kitewake/kernels/half_ring.hpp"

namespace kitewake::kernels::trevisi {

inline constexpr double pi = std::numbers::pi;

// ---- near wake (paper T Sect. 3) -------------------------------------------

// Eq. 19: Eq. 18 linearized in theta_j (complete elliptic integrals).
template <class S>
S near_shape_factor_linear_theta(const S& eta, const S& theta_j) {
  using std::sqrt;
  const S m = 4.0 * (eta - 1.0) / (eta * eta);
  const auto ke = elliptic_ke(m);
  const double sign = value_of(eta) > 0 ? 1.0 : -1.0;
  return -sign * (ke.K + eta / (eta - 2.0) * ke.E) +
         (eta - 1.0) / (eta - 2.0) * 2.0 * theta_j / sqrt(eta * eta - (eta - 1.0) * theta_j * theta_j);
}

// Eq. 20: linearized in theta_j and eta.
template <class S>
S near_shape_factor_linear(const S& eta, const S& theta_j) {
  using std::log;
  using std::sqrt;
  return 1.0 - eta * (1.0 - 0.25 * log(eta * eta)) +
         (eta - 1.0) / (eta - 2.0) * 2.0 * theta_j / sqrt(eta * eta - (eta - 1.0) * theta_j * theta_j);
}

// Eq. 31: the fit of the lifting-line near-wake induction w^n / w_par at
// eta_j = y_j / R_0 (w_par = u_0 C_L / (pi AR), the straight wing's).
template <class S>
S near_induction_fit(const S& eta_j, const S& kappa0) {
  return 1.0 - 1.5 * eta_j - eta_j * eta_j + 0.25 * kappa0 * kappa0;
}

// Eq. 33: near-wake induced drag over C_L^2 / (pi AR).
template <class S>
S near_drag_factor(const S& kappa0) {
  return 1.0 + 0.25 * kappa0 * kappa0 - 1.5 * kappa0 * kappa0 * kappa0;
}

// ---- far wake (paper T Sect. 4, App. A) ------------------------------------

// Eq. 36: axial shape factor of the k-th ring, s = 2 pi k / lambda_0,
// m = 4 (eta_0 - 1) / (eta_0^2 + s^2) < 0.
template <class S>
S ring_axial_shape_factor(const S& eta0, const S& s) {
  using std::sqrt;
  const S q = eta0 * eta0 + s * s;
  const auto ke = elliptic_ke(4.0 * (eta0 - 1.0) / q);
  const S d = (eta0 - 2.0) * (eta0 - 2.0) + s * s;
  return -2.0 * eta0 / sqrt(q) * (ke.K + (eta0 * (eta0 - 2.0) - s * s) / d * ke.E);
}

// Eq. A5: radial shape factor of the k-th ring (F(m) read as K(m)).
template <class S>
S ring_radial_shape_factor(const S& eta0, const S& s) {
  using std::sqrt;
  const S q = eta0 * eta0 + s * s;
  const auto ke = elliptic_ke(4.0 * (eta0 - 1.0) / q);
  const S d = (eta0 - 2.0) * (eta0 - 2.0) + s * s;
  const S om = 1.0 - eta0;
  return 2.0 * eta0 * s / sqrt(q) * (ke.K - (1.0 + om * om + s * s) / d * ke.E);
}

// Sum over k >= 1 of f(-eta_v, s_k) + f(eta_v, s_k), s_k = 2 pi k / lambda_0:
// the two cascades of opposite circulation (Eq. 37, A6). Terms are summed
// while s_k <= s_max; the remainder, a smooth function of s decaying like a
// power, is the Euler-Maclaurin tail: the integral from s_K + ds/2 to s_max'
// by Gauss-Legendre (in 1/s), divided by ds.
template <class S, class F>
S cascade_pair_sum(const S& eta_v, const S& lambda0, F&& f) {
  const S ds = 2.0 * pi / lambda0;
  auto pair = [&](const S& s) { return f(-eta_v, s) + f(eta_v, s); };
  const double s_direct = 60.0;  // ~10 lambda_0 terms: the tail is then below 1e-7 of the sum
  S sum = S(0.0);
  int k = 1;
  for (; value_of(ds) * k <= s_direct; ++k) sum = sum + pair(ds * double(k));
  // Tail: sum_{j >= k} g(s_j) ~ (1/ds) int_{s_k - ds/2}^{inf} g(s) ds (midpoint
  // rule, error O(ds^2 g'')). Substitute s = a / t, t in (0, 1].
  const S a = ds * (double(k) - 0.5);
  static const double x[8] = {0.0198550717512319, 0.1016667612931866, 0.2372337950418355, 0.4082826787521751,
                              0.5917173212478249, 0.7627662049581645, 0.8983332387068134, 0.9801449282487681};
  static const double w[8] = {0.0506142681451881, 0.1111905172266872, 0.1568533229389436, 0.1813418916891810,
                              0.1813418916891810, 0.1568533229389436, 0.1111905172266872, 0.0506142681451881};
  S tail = S(0.0);
  for (int i = 0; i < 8; ++i) {
    const double t = x[i];
    tail = tail + w[i] * pair(a / t) * (a / (t * t));
  }
  return sum + tail / ds;
}

// Eq. 37 with Eq. 36 summed: the sum of the two cascades' axial shape factors.
template <class S>
S far_axial_sum_exact(const S& eta_v, const S& lambda0) {
  return cascade_pair_sum(eta_v, lambda0, [](const S& e, const S& s) { return ring_axial_shape_factor(e, s); });
}
// Eq. 38: its fit.
template <class S>
S far_axial_sum_fit(const S& eta_v, const S& lambda0) {
  using std::pow;
  return 4.5 * pow(eta_v, pi / 2) * pow(lambda0 / (2 * pi), 1.5);
}
// Eq. A6 with Eq. A5 summed, and its fit Eq. A7.
template <class S>
S far_radial_sum_exact(const S& eta_v, const S& lambda0) {
  return cascade_pair_sum(eta_v, lambda0, [](const S& e, const S& s) { return ring_radial_shape_factor(e, s); });
}
template <class S>
S far_radial_sum_fit(const S& eta_v, const S& lambda0) {
  using std::pow;
  return (pi / 12) * pow(eta_v, pi / 2) * pow(lambda0, 1.1);
}

// The far-wake induced velocity at the wing centre over u_0 c, from the sum
// of Eq. 37 with Gamma_0 = 2 b u_0 c (Eq. 28) and y_v = (pi/8) b:
//   w^f / (u_0 c) = (4 / pi^2) sum.
// With the fit this is (1/(4 pi)) kappa_0^(pi/2) lambda_0^(3/2) (Eq. 39) to
// the rounding of Eq. 38's coefficients.
template <class S>
S far_axial_factor(const S& kappa0, const S& lambda0, bool exact) {
  const S eta_v = (pi / 4) * kappa0;
  return (4.0 / (pi * pi)) * (exact ? far_axial_sum_exact(eta_v, lambda0) : far_axial_sum_fit(eta_v, lambda0));
}
template <class S>
S far_radial_factor(const S& kappa0, const S& lambda0, bool exact) {
  const S eta_v = (pi / 4) * kappa0;
  return (4.0 / (pi * pi)) * (exact ? far_radial_sum_exact(eta_v, lambda0) : far_radial_sum_fit(eta_v, lambda0));
}

// ---- closures (paper T Sect. 4.3-4.4) and the comparators (Sect. 5.3) -----

template <class S>
struct SteadyResult {
  S glide_ratio{};   // G (= the wing speed ratio lambda in equilibrium)
  S lambda0{};       // normalized torsional parameter of the wake
  S a_z{}, a_r{};    // axial and radial induction at the wing centre
  int iterations = 0;
  double residual = 0;  // last relative change of the iterated unknown
};

struct ClosureOptions {
  double tolerance = 1e-13;  // relative change of the iterate
  int max_iterations = 500;
};

// Solves x = map(x) by Newton's method on r(x) = map(x) - x, with r'(x) from
// a one-direction dual number over S, so the map must accept both S and
// Dual<S, 1> (a generic lambda). Newton converges quadratically in the value
// and, run in dual arithmetic, in the derivatives too: two more steps after
// the value has converged make the derivatives exact to round-off, however
// slowly the plain iteration x = map(x) would contract. Not converging is a
// RunError with the last residual.
template <class S, class Map>
S solve_fixed_point(const char* what, Map&& map, S x, const ClosureOptions& opt, int& iterations, double& residual) {
  using D = Dual<S, 1>;
  int extra = 2;
  double previous = std::numeric_limits<double>::infinity();
  for (iterations = 1; iterations <= opt.max_iterations; ++iterations) {
    D xd(x);
    xd.d[0] = S(1.0);
    const D f = map(xd);
    const S r = f.v - x, dr = f.d[0] - 1.0;
    const S next = std::abs(value_of(dr)) > 1e-12 ? S(x - r / dr) : S(f.v);
    residual = std::abs(value_of(next) - value_of(x)) / std::max(1e-300, std::abs(value_of(next)));
    if (!std::isfinite(value_of(next)))
      throw RunError(std::string(what) + ": the iteration produced a non-finite value after " +
                     std::to_string(iterations) + " iterations");
    x = next;
    // Converged: the change is below the tolerance, or it stopped shrinking
    // at round-off (the exact far-wake sums are adaptive quadratures, not
    // smooth below about 1e-13, so Newton can stall just above a tight
    // tolerance); then two more steps for the derivatives.
    const bool stalled = residual < 1e-11 && residual >= 0.5 * previous;
    if ((residual <= opt.tolerance || stalled || extra < 2) && extra-- <= 0) return x;
    previous = residual;
  }
  throw RunError(std::string(what) + ": did not converge in " + std::to_string(opt.max_iterations) +
                 " iterations (last relative change " + std::to_string(residual) + ")");
}

template <class S>
void check_operating_point(const S& cl, const S& kappa0, double ar, double cd0) {
  if (!(value_of(cl) > 0)) throw RunError("steady wake: C_L = " + std::to_string(value_of(cl)) + " must be positive");
  if (!(value_of(kappa0) > 0 && value_of(kappa0) < 1))
    throw RunError("steady wake: kappa_0 = " + std::to_string(value_of(kappa0)) + " must lie in (0, 1)");
  if (!(ar > 0) || !(cd0 > 0)) throw RunError("steady wake: AR and C_D0 must be positive");
}

// The glide ratio of Eq. 43 for a given lambda_0: G_0 || G^n || G^f.
template <class S>
S glide_ratio(const S& cl, const S& kappa0, double ar, double cd0, const S& lambda0, bool exact) {
  const S c = cl / (pi * ar);
  return 1.0 / (cd0 / cl + c + c * far_axial_factor(kappa0, lambda0, exact));
}

// Straight wake: no far wake (G_0 || G^n).
template <class S>
S straight_glide_ratio(const S& cl, double ar, double cd0) {
  return 1.0 / (cd0 / cl + cl / (pi * ar));
}

// Explicit closure (Eq. 44-49): the wake moves with the axial velocity at the
// wing, which gives lambda_0 = G_0 in equilibrium (Eq. 49).
template <class S>
SteadyResult<S> explicit_closure(const S& cl, const S& kappa0, double ar, double cd0, bool exact) {
  check_operating_point(cl, kappa0, ar, cd0);
  SteadyResult<S> r;
  const S c = cl / (pi * ar);
  r.lambda0 = cl / cd0;
  r.glide_ratio = glide_ratio(cl, kappa0, ar, cd0, r.lambda0, exact);
  r.a_z = r.glide_ratio * c * (1.0 + far_axial_factor(kappa0, r.lambda0, exact));  // Eq. 46, lambda = G
  r.a_r = r.glide_ratio * c * far_radial_factor(kappa0, r.lambda0, exact);         // Eq. 52 / A8
  return r;
}

// Implicit closure (Eq. 50-52): the far wake moves with the modulus of the
// velocity at the wing, lambda_0 = lambda / sqrt((1 - a_z)^2 + a_r^2), with
// lambda = G(lambda_0) (Eq. 43) in equilibrium; solved by iteration.
template <class S>
SteadyResult<S> implicit_closure(const S& cl, const S& kappa0, double ar, double cd0, bool exact,
                                 const ClosureOptions& opt = {}) {
  using std::sqrt;
  check_operating_point(cl, kappa0, ar, cd0);
  // lambda_0 -> (G, a_z, a_r), for S and for the Newton solver's dual over S.
  auto induction = [&](const auto& l0, auto& g, auto& az, auto& arad) {
    using D = std::decay_t<decltype(l0)>;
    const D c = D(cl) / (pi * ar), k(kappa0);
    g = glide_ratio(D(cl), k, ar, cd0, l0, exact);
    az = g * c * (1.0 + far_axial_factor(k, l0, exact));
    arad = g * c * far_radial_factor(k, l0, exact);
  };
  SteadyResult<S> r;
  r.lambda0 = solve_fixed_point(
      "implicit closure (paper T Eq. 50-52)",
      [&](const auto& l0) {
        using D = std::decay_t<decltype(l0)>;
        D g, az, arad;
        induction(l0, g, az, arad);
        return D(g / sqrt((1.0 - az) * (1.0 - az) + arad * arad));
      },
      S(cl / cd0), opt, r.iterations, r.residual);
  induction(r.lambda0, r.glide_ratio, r.a_z, r.a_r);
  return r;
}

// Gaunaa et al. (2020) far wake (paper T Eq. 53) with paper T's near wake:
//   1/G = 1/G_0 + c + c kappa_0^2 G^2 / (24 (1 - 4 G C_L / (pi^3 AR))^2),
// solved for G by iteration. a_z from the near and far downwash, lambda_0 as
// lambda / (1 - a_z) (Eq. 45); the model has no radial induction.
template <class S>
SteadyResult<S> gaunaa_model(const S& cl, const S& kappa0, double ar, double cd0, const ClosureOptions& opt = {}) {
  check_operating_point(cl, kappa0, ar, cd0);
  auto far = [&](const auto& g) {
    using D = std::decay_t<decltype(g)>;
    const D d = 1.0 - 4.0 * g * D(cl) / (pi * pi * pi * ar);
    return D(D(cl) / (pi * ar) * D(kappa0) * D(kappa0) * g * g / (24.0 * d * d));
  };
  SteadyResult<S> r;
  r.glide_ratio = solve_fixed_point(
      "Gaunaa far-wake model (paper T Eq. 53)",
      [&](const auto& g) {
        using D = std::decay_t<decltype(g)>;
        return D(1.0 / (cd0 / D(cl) + D(cl) / (pi * ar) + far(g)));
      },
      straight_glide_ratio(cl, ar, cd0), opt, r.iterations, r.residual);
  const S c = cl / (pi * ar);
  r.a_z = r.glide_ratio * (c + far(r.glide_ratio));
  r.a_r = S(0.0);
  r.lambda0 = r.glide_ratio / (1.0 - r.a_z);
  return r;
}

// Momentum model of Kheiri et al. (2018) (paper T Eq. 54) applied to the 3D
// polar: a/(1 - a) = (kappa_0 / 4) c (C_L / C_D,k)^2, C_D,k = C_D0 + C_L^2/(pi AR);
// the wing speed ratio is the 3D-polar glide ratio in the reduced wind,
// G = (C_L / C_D,k)(1 - a); a_z adds the near-wake downwash.
template <class S>
SteadyResult<S> momentum_model(const S& cl, const S& kappa0, double ar, double cd0) {
  check_operating_point(cl, kappa0, ar, cd0);
  const S c = cl / (pi * ar);
  const S gk = cl / (cd0 + cl * c);
  const S x = 0.25 * kappa0 * c * gk * gk;
  const S a = x / (1.0 + x);
  SteadyResult<S> r;
  r.glide_ratio = gk * (1.0 - a);
  r.a_z = r.glide_ratio * c + a;
  r.a_r = S(0.0);
  r.lambda0 = r.glide_ratio / (1.0 - r.a_z);
  return r;
}

// ---- at a given wing speed ratio: the orbit's own lambda ------------------
//
// The closures above assume the steady equilibrium of paper T (lambda = G,
// the force balance of Fig. 7a with C_D0). A simulation or an optimization
// has its own force balance (its dynamics and 3D polar) and so its own
// lambda = u_0 / v_r; the wake then follows from the kinematics alone: the
// same equations with G replaced by lambda and no C_D0. At lambda = G of the
// equilibrium call each gives the equilibrium call's a_z, a_r and lambda_0
// (tests/unit/trevisi_test.cpp, TrevisiAtSpeedRatio). glide_ratio is lambda.

template <class S>
void check_speed_ratio(const S& cl, const S& kappa0, double ar, const S& lambda) {
  check_operating_point(cl, kappa0, ar, 1.0);
  if (!(value_of(lambda) > 0))
    throw RunError("steady wake: the wing speed ratio lambda = " + std::to_string(value_of(lambda)) +
                   " must be positive");
}

// Paper T's closures at lambda: explicit, lambda_0 = lambda / (1 - a_z)
// (Eq. 45); implicit, lambda_0 = lambda / sqrt((1 - a_z)^2 + a_r^2) (Eq. 51);
// a_z and a_r from Eq. 46 and 52 with lambda.
template <class S>
SteadyResult<S> closure_at_speed_ratio(const S& cl, const S& kappa0, double ar, const S& lambda, bool exact,
                                       bool implicit, const ClosureOptions& opt = {}) {
  using std::sqrt;
  check_speed_ratio(cl, kappa0, ar, lambda);
  auto induction = [&](const auto& l0, auto& az, auto& arad) {
    using D = std::decay_t<decltype(l0)>;
    const D c = D(cl) / (pi * ar), k(kappa0), lam(lambda);
    az = lam * c * (1.0 + far_axial_factor(k, l0, exact));
    arad = lam * c * far_radial_factor(k, l0, exact);
  };
  SteadyResult<S> r;
  const std::string what = std::string(implicit ? "implicit closure at the orbit's lambda (paper T Eq. 51)"
                                                : "explicit closure at the orbit's lambda (paper T Eq. 45)") +
                           " at C_L " + std::to_string(value_of(cl)) + ", kappa_0 " +
                           std::to_string(value_of(kappa0)) + ", lambda " + std::to_string(value_of(lambda));
  try {
    r.lambda0 = solve_fixed_point(
        what.c_str(),
        [&](const auto& l0) {
          using D = std::decay_t<decltype(l0)>;
          D az, arad;
          induction(l0, az, arad);
          const D axial = 1.0 - az;
          return D(D(lambda) / (implicit ? sqrt(axial * axial + arad * arad) : axial));
        },
        S(lambda / (1.0 - lambda * cl / (pi * ar))), opt, r.iterations, r.residual);
  } catch (const RunError& e) {
    throw RunError(std::string(e.what()) +
                   "; at this loading the closure has no root: the far wake's induction drives a_z to 1 (the "
                   "wake would come to rest), outside paper T's assumptions (the near wake's downwash alone is "
                   "lambda C_L / (pi AR) = " +
                   std::to_string(value_of(lambda * cl / (pi * ar))) + ")");
  }
  induction(r.lambda0, r.a_z, r.a_r);
  r.glide_ratio = lambda;
  return r;
}

// Gaunaa et al.'s far wake at lambda: a_z = lambda (c + far(lambda)).
template <class S>
SteadyResult<S> gaunaa_at_speed_ratio(const S& cl, const S& kappa0, double ar, const S& lambda) {
  check_speed_ratio(cl, kappa0, ar, lambda);
  const S c = cl / (pi * ar);
  const S d = 1.0 - 4.0 * lambda * cl / (pi * pi * pi * ar);
  const S far = c * kappa0 * kappa0 * lambda * lambda / (24.0 * d * d);
  SteadyResult<S> r;
  r.glide_ratio = lambda;
  r.a_z = lambda * (c + far);
  r.a_r = S(0.0);
  r.lambda0 = lambda / (1.0 - r.a_z);
  return r;
}

// Momentum at lambda: with G = lambda and C_L / C_D,k = lambda / (1 - a),
// Eq. 54 becomes a (1 - a) = kappa_0 c lambda^2 / 4, the root below 1/2.
template <class S>
SteadyResult<S> momentum_at_speed_ratio(const S& cl, const S& kappa0, double ar, const S& lambda) {
  using std::sqrt;
  check_speed_ratio(cl, kappa0, ar, lambda);
  const S c = cl / (pi * ar);
  const S disc = 1.0 - kappa0 * c * lambda * lambda;
  if (!(value_of(disc) > 0))
    throw RunError("momentum model: no solution at lambda = " + std::to_string(value_of(lambda)) +
                   " (kappa_0 C_L lambda^2 / (pi AR) = " + std::to_string(1 - value_of(disc)) + " >= 1)");
  const S a = 0.5 * (1.0 - sqrt(disc));
  SteadyResult<S> r;
  r.glide_ratio = lambda;
  r.a_z = lambda * c + a;
  r.a_r = S(0.0);
  r.lambda0 = lambda / (1.0 - r.a_z);
  return r;
}

}  // namespace kitewake::kernels::trevisi
