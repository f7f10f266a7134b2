#pragma once
// The vortex-dipole wake element (paper B Sect. 3.2, Eq. 24-27): the leading
// term of the multipole expansion of the loop element of vortex_loop.hpp.
//
// Sign: Eq. 25 prints the moment along +e_n, but the loop of App. A traversed
// p1 -> p2 -> p3 -> p4 has right-hand normal -e_n. The dipole must be the far
// field of the loop, and a lifting wing's wake must induce downwash between
// its tips, so the moment per unit wake length is
//   m' = -Gamma w e_n        (w = (pi/4) b by default),
// as AWEbox also has it (its ring normal is minus the lift direction). Tests:
// DipoleElement.IsTheFarFieldOfTheLoopElement, *.DownwashBetweenTheTips.
//
//   u'_d = 1/(4 pi) [3 r (r . m') - m' |r|^2] / |r|^5,   r = q - q_v.
// An optional core radius delta replaces |r|^2 by |r|^2 + delta^2 (0 by
// default). At r = 0 without a core the kernel returns zero.

#include <numbers>

#include "kitewake/core/vec3.hpp"
#include "kitewake/interfaces/wake_model.hpp"

namespace kitewake::kernels {

template <class S>
Vec3<S> dipole_moment(const WakeElement<S>& e) {
  return e.normal * (-e.circulation * e.width);
}

// R: the core radius's type (double, or S to differentiate by it).
template <class S, class R = double>
Vec3<S> dipole_element_velocity(const Vec3<S>& q, const WakeElement<S>& e, const R& core_radius = 0.0) {
  using std::sqrt;
  const Vec3<S> r = q - e.position;
  const S r2 = dot(r, r) + core_radius * core_radius;
  if (!(value_of(r2) > 0)) return {};
  const Vec3<S> m = dipole_moment(e);
  const S inv5 = 1.0 / (r2 * r2 * sqrt(r2));
  return (r * (3.0 * dot(r, m)) - m * r2) * (inv5 / (4.0 * std::numbers::pi));
}

}  // namespace kitewake::kernels
