#pragma once
// Circular vortex ring of radius R, centre c, unit normal n, circulation Gamma
// (right-handed about n, so the velocity at the centre is +Gamma/(2R) n).
// Classical closed form in complete elliptic integrals of parameter
//   m = 4 R rho / ((R + rho)^2 + z^2),
// with z = (q - c) . n and rho the distance from the axis:
//   u_z   = Gamma / (2 pi A) [K(m) + (R^2 - rho^2 - z^2) / B E(m)],
//   u_rho = Gamma z / (2 pi rho A) [-K(m) + (R^2 + rho^2 + z^2) / B E(m)],
//   A = sqrt((R + rho)^2 + z^2),  B = (R - rho)^2 + z^2.
// On the axis (rho -> 0) u_rho -> 0 and u_z -> Gamma R^2 / (2 (R^2 + z^2)^(3/2));
// within rho < 1e-9 (R + |z|) the on-axis limit (with u_rho to first order in
// rho) is returned. On the ring itself (B = 0) the velocity is singular and
// the kernel throws a RunError naming the point.

#include <numbers>
#include <string>

#include "kitewake/core/error.hpp"
#include "kitewake/core/vec3.hpp"
#include "kitewake/kernels/elliptic.hpp"

namespace kitewake::kernels {

template <class S>
Vec3<S> ring_velocity(const Vec3<S>& q, const Vec3<S>& centre, const Vec3<S>& normal, const S& radius,
                      const S& gamma) {
  using std::sqrt;
  const Vec3<S> r = q - centre;
  const S z = dot(r, normal);
  const Vec3<S> radial = r - normal * z;
  const S rho2 = dot(radial, radial);
  const double Rv = value_of(radius), zv = value_of(z);
  const double tiny = 1e-9 * (Rv + std::abs(zv));
  const S R2 = radius * radius, z2 = z * z;
  if (!(value_of(rho2) > tiny * tiny)) {
    // On the axis: u_z exact; u_rho = 3 Gamma R^2 z rho / (4 (R^2 + z^2)^(5/2)).
    const S d2 = R2 + z2;
    const S d = sqrt(d2);
    const S uz = gamma * R2 / (2.0 * d2 * d);
    const Vec3<S> ur = radial * (3.0 * gamma * R2 * z / (4.0 * d2 * d2 * d));
    return normal * uz + ur;
  }
  const S rho = sqrt(rho2);
  const S A2 = (radius + rho) * (radius + rho) + z2;
  const S B = (radius - rho) * (radius - rho) + z2;
  if (!(value_of(B) > 1e-24 * Rv * Rv))
    throw RunError("vortex ring: the field point lies on the ring (rho = R, z = 0), where the "
                   "velocity is singular");
  const S A = sqrt(A2);
  const auto ke = elliptic_ke(4.0 * radius * rho / A2);
  const S uz = gamma / (2.0 * std::numbers::pi * A) * (ke.K + (R2 - rho2 - z2) / B * ke.E);
  const S urho = gamma * z / (2.0 * std::numbers::pi * rho * A) * (-ke.K + (R2 + rho2 + z2) / B * ke.E);
  return normal * uz + radial * (urho / rho);
}

}  // namespace kitewake::kernels
