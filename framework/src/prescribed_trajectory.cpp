#include "kitewake/sim/prescribed_trajectory.hpp"

#include <fmt/format.h>

#include "kitewake/core/error.hpp"
#include "kitewake/io/csv.hpp"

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
  PrescribedTrajectory p;
  p.x_ = PeriodicSpline(ts, xs, period);
  p.y_ = PeriodicSpline(ts, ys, period);
  p.z_ = PeriodicSpline(ts, zs, period);
  p.cl_ = PeriodicSpline(ts, cls, period);
  p.psi_ = PeriodicSpline(ts, psis, period);
  return p;
}

}  // namespace kitewake
