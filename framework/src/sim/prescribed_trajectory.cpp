#include "kitewake/sim/prescribed_trajectory.hpp"

#include <fmt/format.h>

#include "kitewake/core/error.hpp"
#include "kitewake/io/csv.hpp"
#include "kitewake/kernels/wing_aerodynamics.hpp"

namespace kitewake {

PrescribedTrajectory PrescribedTrajectory::from_csv(const std::filesystem::path& file, double period) {
  const CsvTable t = CsvTable::read(file, {"t", "x", "y", "z", "CL", "psi"});
  if (t.rows() < 4) throw InputError(fmt::format("{}: {} samples; a periodic trajectory needs at least 4", file.string(), t.rows()));
  std::vector<double> ts, xs, ys, zs, cls, psis;
  for (std::size_t i = 0; i < t.rows(); ++i) {
    if (i > 0 && !(t.number(i, "t") > ts.back()))
      throw InputError(fmt::format("{}: t = {} does not increase", t.where(i), t.number(i, "t")));
    ts.push_back(t.number(i, "t"));
    xs.push_back(t.number(i, "x"));
    ys.push_back(t.number(i, "y"));
    zs.push_back(t.number(i, "z"));
    cls.push_back(t.number(i, "CL"));
    psis.push_back(t.number(i, "psi"));
  }
  if (!(ts.back() - ts.front() < period))
    throw InputError(fmt::format("{}: the samples span {} s, a period or more (period {} s); sample one "
                                 "period without repeating its first point",
                                 file.string(), ts.back() - ts.front(), period));
  std::vector<Vec3<double>> q;
  for (std::size_t i = 0; i < ts.size(); ++i) q.push_back({xs[i], ys[i], zs[i]});
  return PrescribedTrajectory(ts, q, cls, psis, period);
}

namespace {
std::vector<double> component(const std::vector<Vec3<double>>& v, int c) {
  std::vector<double> out;
  for (const auto& p : v) out.push_back(p[c]);
  return out;
}
}  // namespace

PrescribedTrajectory::PrescribedTrajectory(const std::vector<double>& t, const std::vector<Vec3<double>>& q,
                                           const std::vector<double>& cl, const std::vector<double>& psi, double period)
    : x_(t, component(q, 0), period),
      y_(t, component(q, 1), period),
      z_(t, component(q, 2), period),
      cl_(t, cl, period),
      psi_(t, psi, period) {}

void PrescribedTrajectory::set_anchor(const std::vector<double>& t, const std::vector<Vec3<double>>& path, double period) {
  ax_ = PeriodicSpline(t, component(path, 0), period);
  ay_ = PeriodicSpline(t, component(path, 1), period);
  az_ = PeriodicSpline(t, component(path, 2), period);
  anchor_moves_ = true;
}

WingState<double> prescribed_wing_state(const PrescribedTrajectory& tr, double t, const Vec3<double>& wind,
                                        const Vec3<double>& induced) {
  WingState<double> w;
  w.position = tr.position(t);
  w.velocity = tr.velocity(t);
  w.wind = wind;
  w.apparent_wind = wind - w.velocity + induced;
  const Vec3<double> r = w.position - tr.anchor(t);
  w.lift_direction = kernels::rolled_lift_direction(w.apparent_wind, r / norm(r), tr.roll(t));
  w.lift_coefficient = tr.lift_coefficient(t);
  return w;
}

}  // namespace kitewake
