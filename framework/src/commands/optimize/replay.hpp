#pragma once
// What `kitewake optimize` writes for replaying its optimum open loop:
// controls.csv (the piecewise-constant optimal controls over one full loop;
// with role reversal the second half is the first with the wings' controls
// swapped by DaeLayout::control_symmetry) and replay.yaml (a time_marching
// scenario: the same dynamics, wake and convection, the optimal state at
// t = 0, the controls held per interval and repeated every loop). Wake times
// are in units of T inside the OCP; replay.yaml has them in seconds.

#include <filesystem>

#include "kitewake/config/scenario.hpp"
#include "kitewake/ocp/periodic_ocp.hpp"

namespace kitewake {

// With an element wake and orbit.csv, also wake_replay.yaml: the wake marched
// from a vortex-free start along the optimal loop itself (`simulate`'s
// wake_buildup on orbit.csv: prescribed motion, so it shows the wake's
// build-up and decay over the loop however unstable the open loop is).
// Returns false (and writes nothing) when the loop cannot be replayed: role
// reversal on a model without a control symmetry.
bool write_replay(const std::filesystem::path& out, const Scenario& sc, const PeriodicOcp& ocp, const OcpTrajectory& t,
                  bool with_wake);

}  // namespace kitewake
