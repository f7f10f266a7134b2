#pragma once
// The momentum balance of an optimal orbit, beside the induction its wake
// model gives: a check that shares no code with the wake. The wings sweep a
// loop of area A across the wind and the tether pulls with T_x along it, an
// actuator disk of thrust coefficient C_T = T_x / (rho U^2 A / 2); momentum
// theory gives its mean axial induction a from C_T = 4 a (1 - a), and no
// steady flow through the disk above C_T = 1. Private to optimize.

#include <optional>

#include "kitewake/core/export.hpp"
#include "kitewake/ocp/periodic_ocp.hpp"

namespace kitewake {

// The model's wind at wing 1 averaged over the nodes (replay files and the
// balance below take the loop's wind from it).
Vec3<double> loop_wind_at_wing(const PeriodicOcp& ocp, const OcpTrajectory& t);

struct MomentumBalance {
  double thrust_N = 0;         // T_x: the tether force along the wind, averaged over the nodes
  double area_m2 = 0;          // the loop's area across the wind (wing 1's path, per loop)
  double wind_mps = 0;         // U: the loop's wind at the wing
  double thrust_coefficient = 0;
  std::optional<double> axial_induction;  // a; none above C_T = 1
  double induced_along_wind_mps = 0;      // the wake model's w . e_w at the wings, averaged over the nodes
};

// Needs a tether-force output and a wind; none otherwise. The tether runs
// from the ground origin to the anchor node (a moving anchor) or to wing 1.
KITEWAKE_API std::optional<MomentumBalance> momentum_balance(const PeriodicOcp& ocp, const OcpTrajectory& t, double air_density);

}  // namespace kitewake
