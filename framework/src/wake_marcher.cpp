#include "kitewake/sim/wake_marcher.hpp"

#include <cmath>

#include "kitewake/core/error.hpp"

namespace kitewake {

WakeMarcher::WakeMarcher(std::vector<PeriodicWing> wings, std::shared_ptr<const ElementWakeModel> wake,
                         std::shared_ptr<const ConvectionLaw> convection, Vec3<double> wind, double near_wake_cutoff,
                         double dt)
    : wings_(std::move(wings)), wake_(std::move(wake)), convection_(std::move(convection)), wind_(wind),
      cutoff_(near_wake_cutoff), dt_(dt) {
  if (!(dt > 0)) throw InputError("wake marching: the time step must be positive");
}

Vec3<double> WakeMarcher::induced_velocity(const Vec3<double>& point, int observer) const {
  Vec3<double> u{};
  for (const auto& el : elements_) {
    const double age = t_ - el.born;
    const bool own = el.wing == observer;
    if (own && age < cutoff_) continue;
    u += wake_->element_velocity(point, el.e, ElementTag{age, own}) * el.ds;
  }
  return u;
}

void WakeMarcher::step() {
  // The element of this step stands for the wake shed during [t, t + dt]: it
  // is shed at the midpoint ts = t + dt/2 and has moved dt/2 by t + dt (the
  // midpoint rule in the wake age, as the sum of Eq. 51).
  const double ts = t_ + 0.5 * dt_;
  std::vector<Element> born;
  for (int i = 0; i < static_cast<int>(wings_.size()); ++i) {
    const auto& tr = wings_[i].trajectory;
    const Vec3<double> q = tr.position(ts);
    const Vec3<double> ua = wind_ - tr.velocity(ts);
    const Vec3<double> r = q - tr.anchor(ts);
    Vec3<double> et = cross(ua, r / norm(r));
    et = et / norm(et);
    Vec3<double> el = cross(et, ua);
    el = el / norm(el);
    SheddingInput<double> in;
    in.wing_position = q;
    in.apparent_wind = ua;
    in.lift_direction = el * std::cos(tr.roll(ts)) - et * std::sin(tr.roll(ts));
    in.lift_coefficient = tr.lift_coefficient(ts);
    in.span = wings_[i].wing.span;
    in.aspect_ratio = wings_[i].wing.aspect_ratio;
    in.span_efficiency = wings_[i].wing.span_efficiency;
    ConvectionInput<double> c;
    c.wind = wind_;
    c.induced = induced_velocity(q, i);
    c.lift_coefficient = in.lift_coefficient;
    c.airspeed = norm(ua);
    c.aspect_ratio = in.aspect_ratio;
    c.span_efficiency = in.span_efficiency;
    born.push_back({wake_->shed(in), convection_->convection_velocity(c), norm(ua) * dt_, ts, i});
  }
  for (auto& el : elements_) el.e.position += el.velocity * dt_;
  for (auto& el : born) el.e.position += el.velocity * (0.5 * dt_);
  elements_.insert(elements_.end(), born.begin(), born.end());
  t_ += dt_;
}

}  // namespace kitewake
