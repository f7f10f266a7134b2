#include "kitewake/sim/steady_orbit_wake.hpp"

namespace kitewake {

SteadyOrbitWake::SteadyOrbitWake(const PeriodicWing& wing, const SteadyWakeModel& model, const Vec3<double>& wind,
                                 int samples)
    : trajectory_(wing.trajectory) {
  const PrescribedTrajectory& tr = wing.trajectory;
  const double T = tr.period(), w = 1.0 / samples;
  auto& m = averages_;
  for (int k = 0; k < samples; ++k) {  // the averages that need no axis
    const double t = T * k / samples;
    m.centre += tr.position(t) * w;
    m.anchor += tr.anchor(t) * w;
    m.lift_coefficient += tr.lift_coefficient(t) * w;
    m.speed += norm(tr.velocity(t)) * w;
  }
  axis_ = kernels::orbit_axis(m.centre, m.anchor);
  for (int k = 0; k < samples; ++k) {
    const double t = T * k / samples;
    m.radius += norm(kernels::radial_offset(tr.position(t), m.centre, axis_)) * w;
  }
  m.wind_along_axis = dot(wind, axis_);
  op_ = kernels::orbit_operating_point(m, wing.wing.span, wing.wing.aspect_ratio);
  induction_ = model.steady_induction(op_);
}

Vec3<double> SteadyOrbitWake::induced_velocity(double t) const {
  return kernels::steady_far_wake_velocity(trajectory_.position(t), averages_.centre, axis_, averages_.wind_along_axis,
                                           induction_.axial_induction - induction_.near_axial_induction,
                                           induction_.radial_induction);
}

}  // namespace kitewake
