#include "kitewake/sim/periodic_wake.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "kitewake/core/error.hpp"
#include "kitewake/kernels/wing_to_wake.hpp"

namespace kitewake {

PeriodicWake::PeriodicWake(std::vector<PeriodicWing> tracks, std::shared_ptr<const ElementWakeModel> wake,
                           std::shared_ptr<const ConvectionLaw> convection, PeriodicWakeSettings settings)
    : wings_(std::move(tracks)), wake_(std::move(wake)), convection_(std::move(convection)), s_(std::move(settings)) {
  if (wings_.empty()) throw InputError("a periodic wake needs at least one wing");
  if (!(s_.history > s_.near_wake_cutoff) || !(s_.history > s_.other_wake_start))
    throw InputError(fmt::format("history ({} s) must exceed near_wake_cutoff ({} s)", s_.history,
                                 std::max(s_.near_wake_cutoff, s_.other_wake_start)));
  const double P = wings_[0].trajectory.period();
  for (const auto& w : wings_)
    if (std::abs(w.trajectory.period() - P) > 1e-12 * P) throw InputError("all wings must share one period");
  const int K = std::max(8, s_.convection_samples);
  for (int k = 0; k < K; ++k) table_t_.push_back(P * k / K);
  for (int i = 0; i < wings(); ++i) {
    for (double t : table_t_) {
      const auto& tr = wings_[i].trajectory;
      if (!(norm(s_.wind - tr.velocity(t)) > 1e-6))
        throw InputError(fmt::format("wing {}: the apparent wind is zero at t = {} s: no lift, no wake (check the "
                                     "wind and the trajectory)", i + 1, t));
      if (!(norm(tr.position(t) - tr.anchor(t)) > 0))
        throw InputError(fmt::format("wing {} meets its tether anchor at t = {} s", i + 1, t));
    }
    table_.push_back(std::vector<PeriodicSpline>(3, PeriodicSpline(table_t_, std::vector<double>(K, 0.0), P)));
  }
  splits_own_ = split_ages(true);
  splits_other_ = split_ages(false);

  // Does anything depend on the wings' induced velocity? Probe the law.
  ConvectionInput<double> probe;
  probe.wind = s_.wind;
  probe.lift_coefficient = 1;
  probe.airspeed = 50;
  probe.aspect_ratio = wings_[0].wing.aspect_ratio;
  probe.span_efficiency = wings_[0].wing.span_efficiency;
  const Vec3<double> a = convection_->convection_velocity(probe);
  probe.induced = {1, -1, 0.5};
  const Vec3<double> b = convection_->convection_velocity(probe);
  uses_induction_ = s_.induction_in_apparent_wind || norm(a - b) > 0;
  if (!uses_induction_) return;

  double change = 0;
  for (iterations_ = 1; iterations_ <= s_.max_fixed_point_iterations; ++iterations_) {
    std::vector<std::vector<std::vector<double>>> next(wings(), std::vector<std::vector<double>>(3, std::vector<double>(K)));
    change = 0;
    for (int i = 0; i < wings(); ++i)
      for (int k = 0; k < K; ++k) {
        const Vec3<double> w = induced_at_wing(i, table_t_[k]);
        change = std::max(change, norm(w - wing_induction(i, table_t_[k])));
        for (int c = 0; c < 3; ++c) next[i][c][k] = w[c];
      }
    for (int i = 0; i < wings(); ++i)
      for (int c = 0; c < 3; ++c) table_[i][c] = PeriodicSpline(table_t_, next[i][c], P);
    if (change < s_.fixed_point_tolerance) return;
  }
  throw RunError(fmt::format("the induced velocity at the wings (far-wake convection / apparent wind) did not "
                             "converge in {} fixed-point iterations: last change {:.3g} m/s",
                             s_.max_fixed_point_iterations, change));
}

Vec3<double> PeriodicWake::wing_induction(int i, double t) const {
  return {table_[i][0].value(t), table_[i][1].value(t), table_[i][2].value(t)};
}

Vec3<double> PeriodicWake::induced_at_wing(int i, double t) const {
  return induced_velocity(wings_[i].trajectory.position(t), t, i);
}

WingState<double> PeriodicWake::wing_state(int i, double ts) const {
  const Vec3<double> induced = s_.induction_in_apparent_wind ? wing_induction(i, ts) : Vec3<double>{};
  return prescribed_wing_state(wings_[i].trajectory, ts, s_.wind, induced);
}

Vec3<double> PeriodicWake::apparent_wind(int i, double ts) const { return wing_state(i, ts).apparent_wind; }

Vec3<double> PeriodicWake::convection_velocity(int i, const WingState<double>& w, double ts) const {
  return convection_->convection_velocity(kernels::convection_input(w, wing_induction(i, ts), wings_[i].wing));
}

WakeElement<double> PeriodicWake::element(int i, double t, double tau) const {
  const double ts = t - tau;
  const WingState<double> w = wing_state(i, ts);
  WakeElement<double> e = wake_->shed(kernels::shedding_input(w, wings_[i].wing));
  // Rigid convection (Eq. 18, 21).
  e.position += convection_velocity(i, w, ts) * tau;
  e.age = tau;
  return e;
}

std::vector<double> PeriodicWake::split_ages(bool own) const {
  // Where the model changes an element's form, located by sampling and bisection.
  const double start = own ? s_.near_wake_cutoff : s_.other_wake_start;
  std::vector<double> cuts{start};
  const int n = 4096;
  double prev_age = start;
  ElementForm prev = wake_->element_form({prev_age, own, AgeUnit::seconds});
  for (int i = 1; i <= n; ++i) {
    const double age = start + (s_.history - start) * i / n;
    const ElementForm f = wake_->element_form({age, own, AgeUnit::seconds});
    if (f != prev) {
      double lo = prev_age, hi = age;
      for (int it = 0; it < 60; ++it) {
        const double mid = 0.5 * (lo + hi);
        (wake_->element_form({mid, own, AgeUnit::seconds}) == prev ? lo : hi) = mid;
      }
      cuts.push_back(hi);
      prev = f;
    }
    prev_age = age;
  }
  cuts.push_back(s_.history);
  return cuts;
}

Vec3<double> PeriodicWake::wake_velocity(int i, const Vec3<double>& point, double t, bool own) const {
  const auto& cuts = own ? splits_own_ : splits_other_;
  Vec3<double> total{};
  for (std::size_t k = 0; k + 1 < cuts.size(); ++k) {
    QuadratureResult r;
    try {
      r = integrate_adaptive(
          [&](double tau) {
            const WakeElement<double> e = element(i, t, tau);
            const double ds_dtau = norm(apparent_wind(i, t - tau));  // ds = |u_a| dtau (Eq. 23)
            return wake_->element_velocity(point, e, ElementTag{tau, own, AgeUnit::seconds}) * ds_dtau;
          },
          cuts[k], cuts[k + 1], s_.quadrature);
    } catch (const RunError& e) {
      throw RunError(fmt::format("induced velocity of wing {}'s wake at ({:.6g}, {:.6g}, {:.6g}) m, t = {:.6g} s: {}. "
                                 "The wake integral is singular where the wake passes through the point, e.g. at "
                                 "the wing itself with near_wake_cutoff = 0",
                                 i + 1, point.x, point.y, point.z, t, e.what()));
    }
    total += r.value;
  }
  return total;
}

Vec3<double> PeriodicWake::induced_velocity(const Vec3<double>& point, double t, int observer) const {
  Vec3<double> total{};
  for (int i = 0; i < wings(); ++i) total += wake_velocity(i, point, t, i == observer);
  return total;
}

}  // namespace kitewake
