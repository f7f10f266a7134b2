#pragma once
// Biot-Savart velocity of straight vortex filaments (paper B Eq. A10),
// templated on the scalar type.
//
// Finite filament from a to b with circulation Gamma (right-handed about
// b - a), at field point q, with r1 = q - a, r2 = q - b, r0 = b - a:
//   u = Gamma / (4 pi) (r1 x r2) / (|r1 x r2|^2 + delta^2 |r0|^2) r0 . (r1/|r1| - r2/|r2|),
// which is Eq. A10 with |r1 x r2|^2 = |r0|^2 h^2 (h the distance to the line).
// delta is an optional core radius (an algebraic cut-off, h^2 -> h^2 + delta^2),
// 0 by default as in the paper. Its type R is double, or the scalar type S
// when the optimizer differentiates by it (optimize.sensitivities:
// [wake.core_radius]); the kernel is even in delta, so d u / d delta = 0 at 0.
//
// On the filament's line with delta = 0 (h = 0, including its end points) the
// kernels return zero: the principal value, since a straight filament induces
// nothing along its own axis. With a core the velocity is smooth through the
// line and zero on it; at an end point itself (where r1 / |r1| has no
// direction) the kernels return that zero too. No NaN, no division by zero.

#include <numbers>

#include "kitewake/core/vec3.hpp"

namespace kitewake::kernels {

// Relative distance to the line below which a point counts as on it.
inline constexpr double kOnLineTolerance = 1e-12;

// The geometry of a field point q against the filament a -> b, shared by the
// velocity and its directional derivative.
template <class S>
struct FilamentGeometry {
  Vec3<S> r1, r2, r0, c;  // q - a, q - b, b - a, r1 x r2
  S c2, r02;              // |c|^2, |r0|^2
  bool on_line;           // within kOnLineTolerance of the line (and no core), or at an end point

  FilamentGeometry(const Vec3<S>& q, const Vec3<S>& a, const Vec3<S>& b, double core_radius)
      : r1(q - a), r2(q - b), r0(b - a), c(cross(r1, r2)), c2(dot(c, c)), r02(dot(r0, r0)) {
    const double s1 = value_of(dot(r1, r1)), s2 = value_of(dot(r2, r2));
    const double scale = value_of(r02) * (s1 + s2);
    on_line = (core_radius == 0.0 && !(value_of(c2) > kOnLineTolerance * kOnLineTolerance * scale)) ||
              !(s1 > 0) || !(s2 > 0);
  }
};

template <class S, class R = double>
Vec3<S> filament_velocity(const Vec3<S>& q, const Vec3<S>& a, const Vec3<S>& b, const S& gamma,
                          const R& core_radius = 0.0) {
  using std::sqrt;
  const FilamentGeometry<S> f(q, a, b, value_of(core_radius));
  if (f.on_line) return {};
  const S g = dot(f.r0, f.r1) / sqrt(dot(f.r1, f.r1)) - dot(f.r0, f.r2) / sqrt(dot(f.r2, f.r2));
  const S denom = f.c2 + (core_radius * core_radius) * f.r02;
  return f.c * (gamma * g / (4.0 * std::numbers::pi * denom));
}

// Semi-infinite filament from a along the unit vector e (to infinity):
//   u = Gamma / (4 pi) (e x r1) / (h^2 + delta^2) (e . r1 / |r1| + 1),  h^2 = |e x r1|^2.
// On the perpendicular through a this is Gamma / (4 pi h).
template <class S, class R = double>
Vec3<S> semi_infinite_filament_velocity(const Vec3<S>& q, const Vec3<S>& a, const Vec3<S>& e,
                                        const S& gamma, const R& core_radius = 0.0) {
  using std::sqrt;
  const Vec3<S> r1 = q - a;
  const Vec3<S> c = cross(e, r1);
  const S h2 = dot(c, c);
  const S r12 = dot(r1, r1);
  if ((value_of(core_radius) == 0.0 && !(value_of(h2) > kOnLineTolerance * kOnLineTolerance * value_of(r12))) ||
      !(value_of(r12) > 0))
    return {};
  const S g = dot(e, r1) / sqrt(r12) + 1.0;
  return c * (gamma * g / (4.0 * std::numbers::pi * (h2 + core_radius * core_radius)));
}

// Directional derivative (t . grad_q) of filament_velocity: how the velocity
// of the filament a-b changes as the field point moves along t. Closed form,
// from d r1 = d r2 = t:
//   dc = r0 x t,  dD = 2 c . dc,
//   dg = r0 . [(t - r1^ (r1^ . t)) / |r1| - (t - r2^ (r2^ . t)) / |r2|],
//   du = Gamma / (4 pi) [(dc g + c dg) / D - c g dD / D^2].
// Used by the per-unit-length vortex-loop element (paper B Eq. 23).
template <class S, class R = double>
Vec3<S> filament_velocity_derivative(const Vec3<S>& q, const Vec3<S>& a, const Vec3<S>& b,
                                     const S& gamma, const Vec3<S>& t, const R& core_radius = 0.0) {
  using std::sqrt;
  const FilamentGeometry<S> f(q, a, b, value_of(core_radius));
  if (f.on_line) return {};
  const Vec3<S>&r0 = f.r0, &c = f.c;
  const S n1 = sqrt(dot(f.r1, f.r1)), n2 = sqrt(dot(f.r2, f.r2));
  const Vec3<S> u1 = f.r1 / n1, u2 = f.r2 / n2;
  const S g = dot(r0, u1) - dot(r0, u2);
  const S D = f.c2 + (core_radius * core_radius) * f.r02;
  const Vec3<S> dc = cross(r0, t);
  const S dD = 2.0 * dot(c, dc);
  const S dg = (dot(r0, t) - dot(r0, u1) * dot(u1, t)) / n1 - (dot(r0, t) - dot(r0, u2) * dot(u2, t)) / n2;
  const S k = gamma / (4.0 * std::numbers::pi);
  return (dc * g + c * dg) * (k / D) - c * (k * g * dD / (D * D));
}

}  // namespace kitewake::kernels
