#include "kitewake/sim/wake_marcher.hpp"

#include <cmath>

#include "kitewake/core/error.hpp"
#include "kitewake/kernels/wing_to_wake.hpp"

namespace kitewake {

MarchedWake::MarchedWake(std::shared_ptr<const ElementWakeModel> wake, std::shared_ptr<const ConvectionLaw> convection,
                         double near_wake_cutoff)
    : wake_(std::move(wake)), convection_(std::move(convection)), cutoff_(near_wake_cutoff) {}

Vec3<double> MarchedWake::induced_velocity(const Vec3<double>& point, int observer) const {
  Vec3<double> u{};
  for (const auto& el : elements_) {
    const double age = t_ - el.born;
    const bool own = el.wing == observer;
    const double older = age + 0.5 * el.dt;
    if (own && older <= cutoff_) continue;
    if (own && age - 0.5 * el.dt < cutoff_) {
      // The element stands for the ages [age - dt/2, age + dt/2], and the part
      // younger than the cutoff is ignored: the midpoint rule on the older
      // part alone, at its mid-age, where that wake lies further down the
      // chord (it left the wing earlier, at |u_a| = ds/dt). This keeps the
      // sum second order when the cutoff is not a whole number of steps.
      const double mid = 0.5 * (cutoff_ + older), fraction = (older - cutoff_) / el.dt;
      WakeElement<double> part = el.e;
      part.position += part.chord * (el.ds / el.dt * (mid - age));
      part.age = mid;
      u += wake_->element_velocity(point, part, ElementTag{mid, own, AgeUnit::seconds}) * (el.ds * fraction);
      continue;
    }
    u += wake_->element_velocity(point, el.e, ElementTag{age, own, AgeUnit::seconds}) * el.ds;
  }
  return u;
}

void MarchedWake::step(double dt, std::span<const WingState<double>> wings, std::span<const WingInfo> info) {
  if (!(dt > 0)) throw InputError("wake marching: the time step must be positive");
  // The element of this step stands for the wake shed during [t, t + dt]: it
  // is shed at the midpoint ts = t + dt/2 and has moved dt/2 by t + dt (the
  // midpoint rule in the wake age, as the sum of Eq. 51).
  const double ts = t_ + 0.5 * dt;
  std::vector<MarchedElement> born;
  for (std::size_t i = 0; i < wings.size(); ++i) {
    const WingState<double>& w = wings[i];
    const ConvectionInput<double> c =
        kernels::convection_input(w, induced_velocity(w.position, static_cast<int>(i)), info[i]);
    born.push_back({wake_->shed(kernels::shedding_input(w, info[i])), convection_->convection_velocity(c),
                    c.airspeed * dt, dt, ts, static_cast<int>(i)});
  }
  for (auto& el : elements_) el.e.position += el.velocity * dt;
  for (auto& el : born) el.e.position += el.velocity * (0.5 * dt);
  elements_.insert(elements_.end(), born.begin(), born.end());
  t_ += dt;
  // Each element carries its age with its position (WakeElement::age, read
  // by a core that grows): the same t - born induced_velocity tags it with.
  for (auto& el : elements_) el.e.age = t_ - el.born;
}

WakeMarcher::WakeMarcher(std::vector<PeriodicWing> wings, std::shared_ptr<const ElementWakeModel> wake,
                         std::shared_ptr<const ConvectionLaw> convection, Vec3<double> wind, double near_wake_cutoff,
                         double dt)
    : wings_(std::move(wings)), wake_(std::move(wake), std::move(convection), near_wake_cutoff), wind_(wind), dt_(dt) {
  if (!(dt > 0)) throw InputError("wake marching: the time step must be positive");
  for (const auto& w : wings_) info_.push_back(w.wing);
}

void WakeMarcher::step() {
  // The wing's state at the midpoint from its trajectory: kinematic apparent
  // wind, and the lift direction rolled by psi.
  const double ts = time() + 0.5 * dt_;
  std::vector<WingState<double>> states;
  for (const auto& wing : wings_) states.push_back(prescribed_wing_state(wing.trajectory, ts, wind_));
  wake_.step(dt_, states, info_);
}

}  // namespace kitewake
