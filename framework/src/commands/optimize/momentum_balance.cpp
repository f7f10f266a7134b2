#include "momentum_balance.hpp"

#include <cmath>

#include "figures.hpp"

namespace kitewake {

Vec3<double> loop_wind_at_wing(const PeriodicOcp& ocp, const OcpTrajectory& t) {
  const DaeLayout& L = ocp.model().layout();
  Vec3<double> wind{};
  std::vector<WingState<double>> ws(L.wings.size());
  std::vector<Vec3<double>> w(L.wings.size());
  for (std::size_t n = 0; n < t.time.size(); ++n) {
    const std::vector<double> xdot(t.x[n].size(), 0.0);
    DaeArguments<double> a;
    a.xdot = xdot, a.x = t.x[n], a.u = t.u[n], a.z = t.z[n], a.theta = t.theta, a.induced = w;
    ocp.model().wing_states(a, ws);
    wind += ws[0].wind / static_cast<double>(t.time.size());
  }
  return wind;
}

std::optional<MomentumBalance> momentum_balance(const PeriodicOcp& ocp, const OcpTrajectory& t, double air_density) {
  const DaeLayout& L = ocp.model().layout();
  if (L.tether_force_output < 0 || L.wings.empty() || t.x.empty()) return std::nullopt;
  MomentumBalance m;
  const Vec3<double> wind = loop_wind_at_wing(ocp, t);
  m.wind_mps = norm(wind);
  if (!(m.wind_mps > 0)) return std::nullopt;
  const Vec3<double> e = wind / m.wind_mps;
  // An orthonormal basis of the plane across the wind.
  const Vec3<double> helper = std::abs(e.z) < 0.9 ? Vec3<double>{0, 0, 1} : Vec3<double>{1, 0, 0};
  const Vec3<double> e1 = cross(helper, e) / norm(cross(helper, e)), e2 = cross(e, e1);
  // Wing 1's path over the whole period (with role reversal its half, then
  // the other wing's), by the shoelace formula in that plane.
  const int halves = period_halves(L, ocp.settings());
  std::vector<double> u, v;
  for (int h = 0; h < halves; ++h) {
    const int p = L.wings[source_wing(halves, 0, h)].position_index;
    for (const auto& x : t.x) {
      const Vec3<double> q{x[p], x[p + 1], x[p + 2]};
      u.push_back(dot(q, e1)), v.push_back(dot(q, e2));
    }
  }
  double area = 0;
  for (std::size_t i = 0; i < u.size(); ++i) {
    const std::size_t j = (i + 1) % u.size();
    area += 0.5 * (u[i] * v[j] - u[j] * v[i]);
  }
  m.area_m2 = std::abs(area) / ocp.settings().loops_per_period;
  const int tether = L.anchor_position_index >= 0 ? L.anchor_position_index : L.wings[0].position_index;
  double w_along = 0;
  for (std::size_t n = 0; n < t.x.size(); ++n) {
    const Vec3<double> d{t.x[n][tether], t.x[n][tether + 1], t.x[n][tether + 2]};
    m.thrust_N += t.outputs[n][L.tether_force_output] * dot(d, e) / norm(d);
    for (std::size_t c = 0; c + 2 < t.w[n].size(); c += 3) w_along += dot(Vec3<double>{t.w[n][c], t.w[n][c + 1], t.w[n][c + 2]}, e);
  }
  m.thrust_N /= static_cast<double>(t.x.size());
  m.induced_along_wind_mps = w_along / static_cast<double>(t.x.size() * L.wings.size());  // t.w: zeros without a wake
  if (!(m.area_m2 > 0)) return std::nullopt;
  m.thrust_coefficient = m.thrust_N / (0.5 * air_density * m.wind_mps * m.wind_mps * m.area_m2);
  if (m.thrust_coefficient <= 1) m.axial_induction = (1 - std::sqrt(1 - m.thrust_coefficient)) / 2;
  return m;
}

}  // namespace kitewake
