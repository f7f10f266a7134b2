#pragma once
// A wing's prescribed periodic trajectory, read from a CSV with the header
// t,x,y,z,CL,psi (psi: roll angle in rad) sampled over one period and
// interpolated smoothly and periodically (periodic cubic splines).

#include <filesystem>

#include "kitewake/core/export.hpp"
#include "kitewake/core/vec3.hpp"
#include "kitewake/numerics/periodic_spline.hpp"

namespace kitewake {

class KITEWAKE_API PrescribedTrajectory {
 public:
  // Throws InputError naming the file (and line) for malformed or unusable data.
  static PrescribedTrajectory from_csv(const std::filesystem::path& file, double period);

  Vec3<double> position(double t) const { return {x_.value(t), y_.value(t), z_.value(t)}; }
  Vec3<double> velocity(double t) const { return {x_.derivative(t), y_.derivative(t), z_.derivative(t)}; }
  double lift_coefficient(double t) const { return cl_.value(t); }
  double roll(double t) const { return psi_.value(t); }
  double period() const { return x_.period(); }

 private:
  PeriodicSpline x_, y_, z_, cl_, psi_;
};

}  // namespace kitewake
