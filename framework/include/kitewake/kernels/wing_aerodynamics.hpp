#pragma once
// Point-mass wing aerodynamics (paper B Eq. 10-14, 29), shared by the kite models and the
// simulation of prescribed orbits: apparent wind
// u_a = u_inf + w - dq/dt, the lift frame from the tether direction,
//   e_T = u_a x e_r / |.|,  e_L = e_T x u_a / |.|,
//   F_L = 1/2 rho S C_L |u_a|^2 (cos psi e_L - sin psi e_T),
//   F_D = 1/2 rho S C_D |u_a| u_a,  C_D = C_D0 + C_L^2 / (pi AR e).
// (AWEbox rolls the other way, e3 = cos psi e_L + sin psi e_T; we follow the
// paper.)

#include <numbers>

#include "kitewake/core/vec3.hpp"

namespace kitewake::kernels {

struct WingProperties {
  double area = 200;              // S, m^2
  double aspect_ratio = 10;       // AR
  double span_efficiency = 0.749;  // e
  double cd0 = 0.008;             // C_D0
  double mass = 4000;             // m_w, kg
  double span() const { return std::sqrt(area * aspect_ratio); }
};

template <class S>
struct WingAero {
  Vec3<S> apparent_wind, lift_direction, force;  // lift_direction: unit, along F_L
};

// The unit lift direction of a tethered wing (paper B Eq. 12-13): the lift
// frame from the apparent wind and the tether direction e_r, rolled by psi.
template <class S>
Vec3<S> rolled_lift_direction(const Vec3<S>& apparent_wind, const Vec3<S>& tether_direction, const S& roll) {
  using std::cos;
  using std::sin;
  Vec3<S> et = cross(apparent_wind, tether_direction);
  et = et / norm(et);
  Vec3<S> el = cross(et, apparent_wind);
  el = el / norm(el);  // Eq. 12
  return el * cos(roll) - et * sin(roll);
}

// With C_D0 as an input (a model parameter the optimizer can differentiate by).
template <class S>
WingAero<S> wing_aerodynamics(const WingProperties& w, double rho, const Vec3<S>& wind, const Vec3<S>& induced,
                              const Vec3<S>& velocity, const Vec3<S>& tether_direction, const S& cl, const S& roll,
                              const S& cd0) {
  WingAero<S> a;
  a.apparent_wind = wind + induced - velocity;  // Eq. 10-11
  const Vec3<S>& ua = a.apparent_wind;
  a.lift_direction = rolled_lift_direction(ua, tether_direction, roll);
  const S speed = norm(ua);
  const S cd = cd0 + cl * cl / (std::numbers::pi * w.aspect_ratio * w.span_efficiency);  // Eq. 29
  const S q = (0.5 * rho * w.area) * speed;
  a.force = a.lift_direction * (q * cl * speed) + ua * (q * cd);
  return a;
}

template <class S>
WingAero<S> wing_aerodynamics(const WingProperties& w, double rho, const Vec3<S>& wind, const Vec3<S>& induced,
                              const Vec3<S>& velocity, const Vec3<S>& tether_direction, const S& cl, const S& roll) {
  return wing_aerodynamics(w, rho, wind, induced, velocity, tether_direction, cl, roll, S(w.cd0));
}

}  // namespace kitewake::kernels
