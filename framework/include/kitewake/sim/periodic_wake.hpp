#pragma once
// The analytic periodic wake of one wing on a prescribed periodic trajectory
// (paper B Eq. 18-19): the element of age tau at time t was shed at
// t_s = t - tau by the shedding law of the wake model (Eq. 22/30) and has
// since moved rigidly with the convection velocity fixed at shedding
// (Eq. 21, 31-33):
//   y(t, tau) = g(x(t_s)) + tau u_conv(t_s).
// Its induced velocity at a point is the adaptive-quadrature integral over
// tau of u'(p, y(t, tau)) |u_a(t_s)| (Eq. 19, 23, 26), split where the model
// changes an element's form (hybrid, Eq. 28).
//
// The apparent wind for shedding is the kinematic one, u_inf - dq/dt, or
// optionally includes the induced velocity at the wing. When the convection
// law or the apparent wind depends on the induced velocity at the wing (the
// `far` law of Eq. 32), that velocity is found by fixed-point iteration on a
// periodic table of samples over one period.

#include <memory>

#include "kitewake/core/export.hpp"
#include "kitewake/interfaces/convection_law.hpp"
#include "kitewake/interfaces/kite_dynamics.hpp"
#include "kitewake/interfaces/wake_model.hpp"
#include "kitewake/numerics/adaptive_quadrature.hpp"
#include "kitewake/numerics/periodic_spline.hpp"
#include "kitewake/sim/prescribed_trajectory.hpp"

namespace kitewake {

struct PeriodicWakeSettings {
  Vec3<double> wind;            // uniform free stream u_inf
  Vec3<double> tether_anchor;   // e_r points from here to the wing (Eq. 13)
  WingInfo wing;                // span, AR, e
  double near_wake_cutoff = 0;  // tau range of Eq. 19: [near_wake_cutoff, history]
  double history = 0;
  bool induction_in_apparent_wind = false;
  QuadratureOptions quadrature;
  int convection_samples = 64;      // table of the wing's induced velocity over a period
  double fixed_point_tolerance = 1e-6;  // m/s, on that table
  int max_fixed_point_iterations = 50;
};

class KITEWAKE_API PeriodicWake {
 public:
  // Solves the fixed point (if any) at construction. Throws RunError if it
  // does not converge (with the last change) and InputError for unusable
  // settings (zero airspeed, an anchor at the wing, tau range empty).
  PeriodicWake(PrescribedTrajectory trajectory, std::shared_ptr<const ElementWakeModel> wake,
               std::shared_ptr<const ConvectionLaw> convection, PeriodicWakeSettings settings);

  // Induced velocity at `point` at time t. `own_wake`: the observer is the
  // shedding wing itself (the model's near-wake and own-wake rules apply).
  Vec3<double> induced_velocity(const Vec3<double>& point, double t, bool own_wake) const;
  // The induced velocity at the wing itself at time t.
  Vec3<double> induced_at_wing(double t) const;

  WakeElement<double> element(double t, double tau) const;
  Vec3<double> apparent_wind(double t_shed) const;
  int fixed_point_iterations() const { return iterations_; }
  const PrescribedTrajectory& trajectory() const { return trajectory_; }

 private:
  Vec3<double> wing_induction(double t) const;  // the table, interpolated
  Vec3<double> convection_velocity(double t_shed) const;
  std::vector<double> split_ages(bool own_wake) const;

  PrescribedTrajectory trajectory_;
  std::shared_ptr<const ElementWakeModel> wake_;
  std::shared_ptr<const ConvectionLaw> convection_;
  PeriodicWakeSettings s_;
  bool uses_induction_ = false;
  std::vector<double> table_t_;
  std::vector<PeriodicSpline> table_;  // x, y, z of the induced velocity at the wing
  std::vector<double> splits_own_, splits_other_;
  int iterations_ = 0;
};

}  // namespace kitewake
