#include "kitewake/sim/periodic_wake.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "kitewake/core/error.hpp"

namespace kitewake {

PeriodicWake::PeriodicWake(PrescribedTrajectory trajectory, std::shared_ptr<const ElementWakeModel> wake,
                           std::shared_ptr<const ConvectionLaw> convection, PeriodicWakeSettings settings)
    : trajectory_(std::move(trajectory)), wake_(std::move(wake)), convection_(std::move(convection)),
      s_(std::move(settings)) {
  if (!(s_.history > s_.near_wake_cutoff))
    throw InputError(fmt::format("history ({} s) must exceed near_wake_cutoff ({} s)", s_.history,
                                 s_.near_wake_cutoff));
  const double P = trajectory_.period();
  const int K = std::max(8, s_.convection_samples);
  for (int k = 0; k < K; ++k) {
    const double t = P * k / K;
    const Vec3<double> ua = s_.wind - trajectory_.velocity(t);
    if (!(norm(ua) > 1e-6))
      throw InputError(fmt::format("the apparent wind is zero at t = {} s: no lift, no wake (check the wind "
                                   "and the trajectory)", t));
    if (!(norm(trajectory_.position(t) - s_.tether_anchor) > 0))
      throw InputError(fmt::format("the wing meets the tether anchor at t = {} s", t));
    table_t_.push_back(t);
  }
  table_.assign(3, PeriodicSpline(table_t_, std::vector<double>(K, 0.0), P));
  splits_own_ = split_ages(true);
  splits_other_ = split_ages(false);

  // Does anything depend on the wing's induced velocity? Probe the law.
  ConvectionInput<double> probe;
  probe.wind = s_.wind;
  probe.lift_coefficient = 1;
  probe.airspeed = 50;
  probe.aspect_ratio = s_.wing.aspect_ratio;
  probe.span_efficiency = s_.wing.span_efficiency;
  const Vec3<double> a = convection_->convection_velocity(probe);
  probe.induced = {1, -1, 0.5};
  const Vec3<double> b = convection_->convection_velocity(probe);
  uses_induction_ = s_.induction_in_apparent_wind || norm(a - b) > 0;
  if (!uses_induction_) return;

  double change = 0;
  for (iterations_ = 1; iterations_ <= s_.max_fixed_point_iterations; ++iterations_) {
    std::vector<std::vector<double>> next(3, std::vector<double>(K));
    change = 0;
    for (int k = 0; k < K; ++k) {
      const Vec3<double> w = induced_velocity(trajectory_.position(table_t_[k]), table_t_[k], true);
      change = std::max(change, norm(w - wing_induction(table_t_[k])));
      for (int c = 0; c < 3; ++c) next[c][k] = w[c];
    }
    for (int c = 0; c < 3; ++c) table_[c] = PeriodicSpline(table_t_, next[c], P);
    if (change < s_.fixed_point_tolerance) return;
  }
  throw RunError(fmt::format("the induced velocity at the wing (far-wake convection / apparent wind) did not "
                             "converge in {} fixed-point iterations: last change {:.3g} m/s",
                             s_.max_fixed_point_iterations, change));
}

Vec3<double> PeriodicWake::wing_induction(double t) const {
  return {table_[0].value(t), table_[1].value(t), table_[2].value(t)};
}

Vec3<double> PeriodicWake::induced_at_wing(double t) const {
  return induced_velocity(trajectory_.position(t), t, true);
}

Vec3<double> PeriodicWake::apparent_wind(double ts) const {
  Vec3<double> ua = s_.wind - trajectory_.velocity(ts);
  if (s_.induction_in_apparent_wind) ua += wing_induction(ts);
  return ua;
}

Vec3<double> PeriodicWake::convection_velocity(double ts) const {
  ConvectionInput<double> in;
  in.wind = s_.wind;
  in.induced = wing_induction(ts);
  in.lift_coefficient = trajectory_.lift_coefficient(ts);
  in.airspeed = norm(apparent_wind(ts));
  in.aspect_ratio = s_.wing.aspect_ratio;
  in.span_efficiency = s_.wing.span_efficiency;
  return convection_->convection_velocity(in);
}

WakeElement<double> PeriodicWake::element(double t, double tau) const {
  const double ts = t - tau;
  const Vec3<double> q = trajectory_.position(ts);
  const Vec3<double> ua = apparent_wind(ts);
  // Lift direction with roll (paper B Eq. 10, 12, 13).
  const Vec3<double> er = (q - s_.tether_anchor) / norm(q - s_.tether_anchor);
  Vec3<double> et = cross(ua, er);
  et = et / norm(et);
  Vec3<double> el = cross(et, ua);
  el = el / norm(el);
  const double psi = trajectory_.roll(ts);
  SheddingInput<double> in;
  in.wing_position = q;
  in.apparent_wind = ua;
  in.lift_direction = el * std::cos(psi) - et * std::sin(psi);
  in.lift_coefficient = trajectory_.lift_coefficient(ts);
  in.span = s_.wing.span;
  in.aspect_ratio = s_.wing.aspect_ratio;
  in.span_efficiency = s_.wing.span_efficiency;
  WakeElement<double> e = wake_->shed(in);
  e.position += convection_velocity(ts) * tau;  // rigid convection (Eq. 18, 21)
  return e;
}

std::vector<double> PeriodicWake::split_ages(bool own) const {
  // Where the model changes an element's form, located by sampling and bisection.
  std::vector<double> cuts{s_.near_wake_cutoff};
  const int n = 4096;
  double prev_age = s_.near_wake_cutoff;
  ElementForm prev = wake_->element_form({prev_age, own});
  for (int i = 1; i <= n; ++i) {
    const double age = s_.near_wake_cutoff + (s_.history - s_.near_wake_cutoff) * i / n;
    const ElementForm f = wake_->element_form({age, own});
    if (f != prev) {
      double lo = prev_age, hi = age;
      for (int it = 0; it < 60; ++it) {
        const double mid = 0.5 * (lo + hi);
        (wake_->element_form({mid, own}) == prev ? lo : hi) = mid;
      }
      cuts.push_back(hi);
      prev = f;
    }
    prev_age = age;
  }
  cuts.push_back(s_.history);
  return cuts;
}

Vec3<double> PeriodicWake::induced_velocity(const Vec3<double>& point, double t, bool own) const {
  const auto& cuts = own ? splits_own_ : splits_other_;
  Vec3<double> total{};
  for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
    QuadratureResult r;
    try {
      r = integrate_adaptive(
        [&](double tau) {
          const WakeElement<double> e = element(t, tau);
          const double ds_dtau = norm(apparent_wind(t - tau));  // ds = |u_a| dtau (Eq. 23)
          return wake_->element_velocity(point, e, ElementTag{tau, own}) * ds_dtau;
        },
        cuts[i], cuts[i + 1], s_.quadrature);
    } catch (const RunError& e) {
      throw RunError(fmt::format("induced velocity at ({:.6g}, {:.6g}, {:.6g}) m, t = {:.6g} s: {}. The wake "
                                 "integral is singular where the wake passes through the point, e.g. at the "
                                 "wing itself with near_wake_cutoff = 0",
                                 point.x, point.y, point.z, t, e.what()));
    }
    total += r.value;
  }
  return total;
}

}  // namespace kitewake
