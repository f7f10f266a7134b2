#pragma once
// Tether drag lumped on the end nodes of a straight tether segment (paper B
// Eq. 15-16; the scheme of AWEbox, paper B's own code): the segment is split into n elements; element k, with end points
// interpolated between the lower node L and the upper node U, has the drag
//   D_k = C_d 1/2 rho |u_a| d |L_k x u_a^| u_a,   u_a = u_w(z_mid) - v_mid
// (along the full apparent velocity; only the reference area is projected),
// and the lever rule puts s_k = (k + 1/2)/n of it on U and the rest on L, so
// the end forces have the resultant and the moment of the distributed drag.

#include "kitewake/core/vec3.hpp"

namespace kitewake::models {

template <class S>
struct EndForces {
  Vec3<S> lower, upper;
};

template <class S, class Wind>
EndForces<S> lumped_tether_drag(const Vec3<S>& qL, const Vec3<S>& vL, const Vec3<S>& qU, const Vec3<S>& vU,
                                const S& diameter, double cd, double rho, int elements, const Wind& wind) {
  using std::sqrt;
  EndForces<S> f;
  const Vec3<S> dq = qU - qL, dv = vU - vL;
  const Vec3<S> seg = dq * (1.0 / elements);
  for (int k = 0; k < elements; ++k) {
    const double s = (k + 0.5) / elements;
    const Vec3<S> qm = qL + dq * s, vm = vL + dv * s;
    const Vec3<S> ua = wind.at(qm) - vm;
    const S speed = sqrt(dot(ua, ua) + 1e-12);  // smooth at zero relative wind, as AWEbox
    const Vec3<S> c = cross(seg, ua);
    const S perp = sqrt(dot(c, c) / (speed * speed) + 1e-12);  // |L x u_a^|
    const Vec3<S> d = ua * (cd * 0.5 * rho * speed * diameter * perp);
    f.upper += d * s;
    f.lower += d * (1.0 - s);
  }
  return f;
}

}  // namespace kitewake::models
