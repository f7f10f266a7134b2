#pragma once
// Half a vortex ring, evaluated in its own plane (paper T Sect. 3.1): the
// near vortex filament of a wing on a circular orbit, idealized as the first
// half revolution of the trailed filament (radius R_f, from angle 0 to pi),
// seen from a point p_j at radius R_j and angular distance theta_j from the
// filament origin. Its axial induced velocity is (paper T Eq. 17)
//   w = -Gamma / (4 pi DR) Upsilon^n(eta, theta_j),   DR = R_j - R_f,
//   eta = DR / R_j,
// with the shape factor Upsilon^n in closed form (Eq. 18, incomplete elliptic
// integrals of parameter m = 4 (eta - 1) / eta^2, negative for eta < 1).

#include <numbers>

#include "kitewake/kernels/elliptic.hpp"

namespace kitewake::kernels {

// Paper T Eq. 18. eta = 0 (the point on the filament) is singular and eta >= 1
// (R_f <= 0) meaningless: RunError.
template <class S>
S half_ring_shape_factor(const S& eta, const S& theta_j) {
  using std::cos;
  using std::sin;
  using std::sqrt;
  const double ev = value_of(eta);
  if (!(ev < 1.0) || ev == 0.0)
    throw RunError("half-ring shape factor: eta = " + std::to_string(ev) +
                   " is outside eta < 1, eta != 0 (eta = 0 puts the point on the filament)");
  const S m = 4.0 * (eta - 1.0) / (eta * eta);
  const double sign = ev > 0 ? 1.0 : -1.0;
  auto antiderivative = [&](const S& th) {
    const auto fe = incomplete_elliptic_fe(S(0.5 * th), m);
    const S root = sqrt(eta * eta + 2.0 * (eta - 1.0) * (cos(th) - 1.0));
    return sign * (fe.K + eta / (eta - 2.0) * fe.E) - (eta - 1.0) / (eta - 2.0) * 2.0 * sin(th) / root;
  };
  // Upsilon = -[G]_{-theta_j}^{pi - theta_j}
  return -(antiderivative(std::numbers::pi - theta_j) - antiderivative(-theta_j));
}

// Axial velocity (along the ring's right-handed normal) induced in the ring
// plane by the half ring of circulation Gamma and radius R_f at radius R_j.
template <class S>
S half_ring_axial_velocity(const S& gamma, const S& filament_radius, const S& radius, const S& theta_j) {
  const S dr = radius - filament_radius;
  return -gamma / (4.0 * std::numbers::pi * dr) * half_ring_shape_factor(dr / radius, theta_j);
}

}  // namespace kitewake::kernels
