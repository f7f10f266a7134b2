#pragma once
// A steady wake model (paper T) on a prescribed periodic orbit: the loop's
// operating point from `samples` instants evenly spread over the period
// (kernels/steady_orbit.hpp, the same averages the optimizer takes at its
// collocation nodes), the model's inductions there, and the far wake's
// induced velocity at the wing at any instant.

#include "kitewake/interfaces/wake_model.hpp"
#include "kitewake/kernels/steady_orbit.hpp"
#include "kitewake/sim/periodic_wake.hpp"

namespace kitewake {

class KITEWAKE_API SteadyOrbitWake {
 public:
  // `wind`: the uniform free stream u_inf.
  SteadyOrbitWake(const PeriodicWing& wing, const SteadyWakeModel& model, const Vec3<double>& wind, int samples);

  Vec3<double> induced_velocity(double t) const;
  const kernels::OrbitAverages<double>& averages() const { return averages_; }
  const SteadyOperatingPoint<double>& operating_point() const { return op_; }
  const SteadyInduction<double>& induction() const { return induction_; }
  const Vec3<double>& axis() const { return axis_; }

 private:
  PrescribedTrajectory trajectory_;
  kernels::OrbitAverages<double> averages_;
  Vec3<double> axis_;
  SteadyOperatingPoint<double> op_;
  SteadyInduction<double> induction_;
};

}  // namespace kitewake
