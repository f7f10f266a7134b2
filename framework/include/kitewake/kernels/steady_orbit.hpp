#pragma once
// A steady wake model (paper T) applied to an orbit that is not the steady
// circle of paper T: a simulated or optimized loop. The operating point is
// taken from the loop's averages, the same in `simulate` (samples of a
// prescribed orbit) and `optimize` (collocation nodes, differentiably):
//   centre C = <q>, anchor A = <q_anchor>, axis n = (C - A) / |C - A|
//     (the tether's mean direction: paper T's axis along the wind is the
//     special case of a horizontal tether);
//   radius R_0 = <|(q - C) - ((q - C) . n) n|>, kappa_0 = (b/2) / R_0 (Eq. 22);
//   v_r = <u_inf . n> (the wind along the axis), u_0 = <|dq/dt|>,
//     lambda = u_0 / v_r (the orbit's wing speed ratio);
//   C_L = <C_L>.
// The model gives a_z, a_r and the near-wake part of a_z at that point; the
// induced velocity at a wing at q is
//   w = v_r ( -(a_z - a_near) n + a_r e_r ),  e_r = the unit radial of q,
// the far wake only: the consumer's 3D polar already has the near wake's
// induced drag (paper T Sect. 3.4: it equals the straight wing's). The loop
// is assumed to be near a circle: its deviation from one is not modelled.

#include <cmath>

#include "kitewake/core/scalar.hpp"
#include "kitewake/core/vec3.hpp"
#include "kitewake/interfaces/wake_model.hpp"

namespace kitewake::kernels {

// The loop averages the operating point is made of.
template <class S>
struct OrbitAverages {
  Vec3<S> centre, anchor;
  S lift_coefficient{}, speed{}, radius{}, wind_along_axis{};
};

template <class S>
Vec3<S> orbit_axis(const Vec3<S>& centre, const Vec3<S>& anchor) {
  const Vec3<S> d = centre - anchor;
  return d / norm(d);
}

// The component of q - C normal to the axis.
template <class S>
Vec3<S> radial_offset(const Vec3<S>& q, const Vec3<S>& centre, const Vec3<S>& axis) {
  const Vec3<S> r = q - centre;
  return r - axis * dot(r, axis);
}

template <class S>
SteadyOperatingPoint<S> orbit_operating_point(const OrbitAverages<S>& m, double span, double aspect_ratio) {
  SteadyOperatingPoint<S> op;
  op.lift_coefficient = m.lift_coefficient;
  op.inverse_turning_ratio = (0.5 * span) / m.radius;
  op.aspect_ratio = aspect_ratio;
  op.wing_speed_ratio = m.speed / m.wind_along_axis;
  return op;
}

// The far wake's induced velocity at q (the formula above), from the axial
// and radial far-wake inductions a_far = a_z - a_near and a_r.
template <class S>
Vec3<S> steady_far_wake_velocity(const Vec3<S>& q, const Vec3<S>& centre, const Vec3<S>& axis,
                                 const S& wind_along_axis, const S& axial_far, const S& radial) {
  const Vec3<S> r = radial_offset(q, centre, axis);
  return (axis * (-axial_far) + r * (radial / norm(r))) * wind_along_axis;
}

}  // namespace kitewake::kernels
