#pragma once
// The lifting-line near-wake induction of paper T Eq. 30 by numerical
// integration, for an elliptic wing on a circular orbit with the roll-free
// circulation of Eq. 27-29. With y_f = (b/2) cos(alpha), Gamma_0 = 2 b w_par:
//   w^n(eta_j) / w_par = (1/pi) PV int_0^pi (cos a - kappa_0 cos 2a) Upsilon(eta(a)) / (cos a - cos a_j) da,
//   eta(a) = kappa_0 (cos a_j - cos a) / (1 + kappa_0 cos a_j),  eta_j = kappa_0 cos a_j,
// positive for downwash as paper T's Eq. 31 writes it. The principal value is
// taken by subtracting the integrand's value at a_j (Glauert: the PV of
// 1/(cos a - cos a_j) vanishes). A validation tool (double only).

#include "kitewake/core/export.hpp"

namespace kitewake::kernels::trevisi {

enum class NearShape {
  exact,     // Upsilon^n of Eq. 18
  linear,    // Eq. 20
  straight,  // Upsilon^n = 1: straight trailed filaments
};

KITEWAKE_API double near_induction_numeric(double eta_j, double kappa0, NearShape shape, double tolerance = 1e-10);

}  // namespace kitewake::kernels::trevisi
