#pragma once
// Vortex-loop wake elements (paper B Sect. 3.1 and App. A).
//
// An element (q_v, Gamma, e_n, e_c, w) is a rectangle centred at q_v with
// spanwise side w (the trailing-filament separation, (pi/4) b by default)
// along e_b = e_n x e_c and chordwise side ds along e_c, traversed
// p1 -> p2 -> p3 -> p4 (Eq. A6-A9). That loop turns clockwise seen from +e_n:
// its right-hand normal is -e_n, so with Gamma > 0 it induces downwash
// (against the lift) inside, as a lifting wing's wake does.

#include <numbers>
#include <type_traits>

#include "kitewake/core/vec3.hpp"
#include "kitewake/interfaces/wake_model.hpp"
#include "kitewake/kernels/biot_savart.hpp"

namespace kitewake::kernels {

// Velocity of the finite rectangular loop of chordwise extent ds (Eq. A1-A10).
template <class S, class R = double>
Vec3<S> rectangular_loop_velocity(const Vec3<S>& q, const WakeElement<S>& e, const S& ds,
                                  const R& core_radius = 0.0) {
  const Vec3<S> eb = cross(e.normal, e.chord);
  const Vec3<S> hc = e.chord * (0.5 * ds), hb = eb * (0.5 * e.width);
  const Vec3<S> p1 = e.position - hc - hb, p2 = e.position - hc + hb;
  const Vec3<S> p3 = e.position + hc + hb, p4 = e.position + hc - hb;
  return filament_velocity(q, p1, p2, e.circulation, core_radius) +
         filament_velocity(q, p2, p3, e.circulation, core_radius) +
         filament_velocity(q, p3, p4, e.circulation, core_radius) +
         filament_velocity(q, p4, p1, e.circulation, core_radius);
}

// The velocity per unit chordwise length d u_loop / d ds at ds = 0 (Eq. 23
// without its factor |u_a|, which is the ds/dtau weight of the integral).
// Closed form: the two spanwise filaments (at chord offsets -+ds/2, opposite
// senses) give ds times the derivative of one spanwise filament's velocity as
// the field point moves along e_c; the two chordwise filaments (at -+w/2, each
// of length ds) give ds times the velocity of a filament element,
// Gamma/(4 pi) (e_c x r) h^2 / (|r|^3 (h^2 + delta^2)), the limit of the
// regularized finite filament.
// R: the core radius's type (double, or S to differentiate by it).
template <class S, class R = double>
Vec3<S> loop_element_velocity(const Vec3<S>& q, const WakeElement<S>& e, const R& core_radius = 0.0) {
  using std::sqrt;
  const Vec3<S> eb = cross(e.normal, e.chord);
  const Vec3<S> hb = eb * (0.5 * e.width);
  const Vec3<S> a = e.position - hb, b = e.position + hb;  // spanwise filament at ds = 0
  Vec3<S> u = filament_velocity_derivative(q, a, b, e.circulation, e.chord, core_radius);
  const R delta2 = core_radius * core_radius;
  auto element = [&](const Vec3<S>& at, double sense) {
    const Vec3<S> r = q - at;
    const S r2 = dot(r, r);
    if (!(value_of(r2) > 0)) return Vec3<S>{};  // at the filament tip: principal value 0
    const Vec3<S> c = cross(e.chord, r);
    const S h2 = dot(c, c);
    // Without a core the factor is 1; a core carried as an AD value (R = S)
    // keeps its derivatives at 0 too (the second is -2 / h^2 there), and
    // h2 / h2 is exactly 1.
    const bool no_core = value_of(delta2) == 0.0 && (std::is_same_v<R, double> || !(value_of(h2) > 0));
    const S factor = no_core ? S(1.0) : h2 / (h2 + delta2);
    return c * (sense * e.circulation * factor / (4.0 * std::numbers::pi * r2 * sqrt(r2)));
  };
  u += element(b, +1.0);  // filament p2 -> p3: at +w/2 along +e_c
  u += element(a, -1.0);  // filament p4 -> p1: at -w/2 along -e_c
  return u;
}

}  // namespace kitewake::kernels
