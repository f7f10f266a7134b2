#pragma once
// The shedding law of the continuous vortex wakes (paper B Eq. 22, with the
// span efficiency of Eq. 30): the element shed by a wing sits at the wing,
// carries the trailing-vortex circulation of an elliptic wing from the
// Kutta-Joukowski theorem,
//   Gamma = 2 b / (pi AR e) C_L |u_a|,
// its chord axis follows the apparent wind and its normal the lift. Shared by
// every element wake plugin, so all of them shed the same wake.

#include <numbers>

#include "kitewake/core/vec3.hpp"
#include "kitewake/interfaces/wake_model.hpp"

namespace kitewake::kernels {

// `separation_factor` times the span is the distance between the two trailing
// filaments: pi/4 for the rolled-up tip vortices of an elliptic wing (Gaunaa
// et al. 2020, paper B Sect. 3.1).
template <class S>
WakeElement<S> shed_trailing_element(const SheddingInput<S>& in, double separation_factor) {
  WakeElement<S> e;
  e.position = in.wing_position;
  const S airspeed = norm(in.apparent_wind);
  e.circulation = (2.0 * in.span / (std::numbers::pi * in.aspect_ratio * in.span_efficiency)) *
                  in.lift_coefficient * airspeed;
  e.chord = in.apparent_wind / airspeed;
  // The lift is orthogonal to u_a by definition (Eq. 22); removing any
  // component along the chord keeps the element frame orthonormal when a
  // caller's lift direction is only nearly so.
  const Vec3<S> n = in.lift_direction - e.chord * dot(in.lift_direction, e.chord);
  e.normal = n / norm(n);
  e.width = S(separation_factor * in.span);
  return e;
}

}  // namespace kitewake::kernels
