#pragma once
// The analytic periodic wake of one or more wings on prescribed periodic
// trajectories (paper B Eq. 18-19): the element of age tau at time t was shed at
// t_s = t - tau by the shedding law of the wake model (Eq. 22/30) and has
// since moved rigidly with the convection velocity fixed at shedding
// (Eq. 21, 31-33):
//   y(t, tau) = g(x(t_s)) + tau u_conv(t_s).
// Its induced velocity at a point is the adaptive-quadrature integral over
// tau of u'(p, y(t, tau)) |u_a(t_s)| (Eq. 19, 23, 26), split where the model
// changes an element's form (hybrid, Eq. 28).
//
// Each wing sheds its own wake; the velocity seen by wing i sums its own wake
// (the model's near-wake and own-wake rules apply) and the others' (Eq. 19).
// The apparent wind for shedding is the kinematic one, u_inf - dq/dt, or
// optionally includes the induced velocity at the wing. When the convection
// law or the apparent wind depends on the induced velocity at the wings (the
// `far` law of Eq. 32), those velocities are found by fixed-point iteration
// on periodic tables of samples over one period.

#include <memory>

#include "kitewake/core/export.hpp"
#include "kitewake/interfaces/convection_law.hpp"
#include "kitewake/interfaces/kite_dynamics.hpp"
#include "kitewake/interfaces/wake_model.hpp"
#include "kitewake/numerics/adaptive_quadrature.hpp"
#include "kitewake/numerics/periodic_spline.hpp"
#include "kitewake/sim/prescribed_trajectory.hpp"

namespace kitewake {

struct PeriodicWing {
  PrescribedTrajectory trajectory;  // with its tether anchor (Eq. 13)
  WingInfo wing;                    // span, AR, e
};

struct PeriodicWakeSettings {
  Vec3<double> wind;            // uniform free stream u_inf
  double near_wake_cutoff = 0;  // T of Eq. 19: a wing sees its own wake for tau in [T, history]
  double other_wake_start = 0;  // ... and the other wings' wakes (and a field point all wakes) from here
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
  PeriodicWake(std::vector<PeriodicWing> tracks, std::shared_ptr<const ElementWakeModel> wake,
               std::shared_ptr<const ConvectionLaw> convection, PeriodicWakeSettings settings);

  // Induced velocity of all wakes at `point` at time t, seen by wing
  // `observer` (its own wake gets the own-wake rules), or by no wing (-1).
  Vec3<double> induced_velocity(const Vec3<double>& point, double t, int observer) const;
  // The induced velocity of one wing's wake alone.
  Vec3<double> wake_velocity(int wing, const Vec3<double>& point, double t, bool own_wake) const;
  // The induced velocity at wing i itself at time t.
  Vec3<double> induced_at_wing(int wing, double t) const;

  WakeElement<double> element(int wing, double t, double tau) const;
  Vec3<double> apparent_wind(int wing, double t_shed) const;
  int fixed_point_iterations() const { return iterations_; }
  int wings() const { return static_cast<int>(wings_.size()); }
  const PeriodicWing& wing(int i) const { return wings_[i]; }
  const PeriodicWakeSettings& settings() const { return s_; }

 private:
  Vec3<double> wing_induction(int wing, double t) const;  // the table, interpolated
  // The wing's state at shedding (the apparent wind with the induction if the settings say so).
  WingState<double> wing_state(int wing, double t_shed) const;
  Vec3<double> convection_velocity(int wing, const WingState<double>& at_shedding, double t_shed) const;
  std::vector<double> split_ages(bool own_wake) const;

  std::vector<PeriodicWing> wings_;
  std::shared_ptr<const ElementWakeModel> wake_;
  std::shared_ptr<const ConvectionLaw> convection_;
  PeriodicWakeSettings s_;
  bool uses_induction_ = false;
  std::vector<double> table_t_;
  std::vector<std::vector<PeriodicSpline>> table_;  // per wing: x, y, z of the induced velocity at it
  std::vector<double> splits_own_, splits_other_;
  int iterations_ = 0;
};

}  // namespace kitewake
