#include "kitewake/kernels/trevisi_lifting_line.hpp"

#include <cmath>

#include "kitewake/core/error.hpp"
#include "kitewake/kernels/trevisi_wake.hpp"
#include "kitewake/numerics/adaptive_quadrature.hpp"

namespace kitewake::kernels::trevisi {

double near_induction_numeric(double eta_j, double kappa0, NearShape shape, double tolerance) {
  if (!(kappa0 > 0 && kappa0 < 1)) throw InputError("near_induction_numeric: kappa_0 must lie in (0, 1)");
  if (!(std::abs(eta_j) < kappa0)) throw InputError("near_induction_numeric: |eta_j| must be below kappa_0 (on the wing)");
  const double aj = std::acos(eta_j / kappa0);
  auto upsilon = [&](double a) {
    const double eta = kappa0 * (std::cos(aj) - std::cos(a)) / (1 + kappa0 * std::cos(aj));
    if (shape == NearShape::straight || std::abs(eta) < 1e-14) return 1.0;  // Upsilon -> 1 as eta -> 0
    return shape == NearShape::exact ? half_ring_shape_factor(eta, 0.0) : near_shape_factor_linear(eta, 0.0);
  };
  auto g = [&](double a) { return (std::cos(a) - kappa0 * std::cos(2 * a)) * upsilon(a); };
  const double gj = g(aj);
  auto f = [&](double a) {
    const double d = std::cos(a) - std::cos(aj);
    return Vec3<double>{std::abs(d) < 1e-15 ? 0.0 : (g(a) - gj) / d, 0, 0};
  };
  QuadratureOptions opt;
  opt.abs_tol = tolerance;
  opt.rel_tol = tolerance;
  const double left = integrate_adaptive(f, 0, aj, opt).value.x;
  const double right = integrate_adaptive(f, aj, std::numbers::pi, opt).value.x;
  return (left + right) / std::numbers::pi;
}

}  // namespace kitewake::kernels::trevisi
