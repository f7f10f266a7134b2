#pragma once
// A wing's prescribed periodic trajectory: position, C_L and roll psi (rad)
// sampled over one period and interpolated smoothly and periodically
// (periodic cubic splines), with the tether anchor that e_r points away from
// (paper B Eq. 13): a fixed point (the ground station) or a periodic path
// (the dual kite's junction node).

#include <filesystem>
#include <vector>

#include "kitewake/core/export.hpp"
#include "kitewake/core/vec3.hpp"
#include "kitewake/interfaces/kite_dynamics.hpp"
#include "kitewake/numerics/periodic_spline.hpp"

namespace kitewake {

class KITEWAKE_API PrescribedTrajectory {
 public:
  // From a CSV with the header t,x,y,z,CL,psi. Throws InputError naming the
  // file (and line) for malformed or unusable data.
  static PrescribedTrajectory from_csv(const std::filesystem::path& file, double period);
  // From samples: t strictly increasing over less than one period.
  PrescribedTrajectory(const std::vector<double>& t, const std::vector<Vec3<double>>& q, const std::vector<double>& cl,
                       const std::vector<double>& psi, double period);
  PrescribedTrajectory() = default;

  void set_anchor(const Vec3<double>& fixed) { anchor_fixed_ = fixed, anchor_moves_ = false; }
  void set_anchor(const std::vector<double>& t, const std::vector<Vec3<double>>& path, double period);
  Vec3<double> anchor(double t) const {
    return anchor_moves_ ? Vec3<double>{ax_.value(t), ay_.value(t), az_.value(t)} : anchor_fixed_;
  }

  Vec3<double> position(double t) const { return {x_.value(t), y_.value(t), z_.value(t)}; }
  Vec3<double> velocity(double t) const { return {x_.derivative(t), y_.derivative(t), z_.derivative(t)}; }
  double lift_coefficient(double t) const { return cl_.value(t); }
  double roll(double t) const { return psi_.value(t); }
  double period() const { return x_.period(); }

 private:
  PeriodicSpline x_, y_, z_, cl_, psi_;
  Vec3<double> anchor_fixed_{};
  bool anchor_moves_ = false;
  PeriodicSpline ax_, ay_, az_;
};

// The state of a wing flying `tr` at time t in `wind`: its apparent wind
// u_inf - dq/dt + `induced` (zero: kinematic), and its lift direction from
// the tether direction, rolled by psi (paper B Eq. 10-13).
KITEWAKE_API WingState<double> prescribed_wing_state(const PrescribedTrajectory& tr, double t, const Vec3<double>& wind,
                                                     const Vec3<double>& induced = {});

}  // namespace kitewake
