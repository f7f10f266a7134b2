#pragma once
// `kitewake simulate FILE.yaml --out DIR`: the wake of one or two wings on a
// prescribed periodic orbit (paper B Sect. 4).
//  - periodic_orbit: the periodic analytic wake (Eq. 18-19) with the chosen
//    convection law; over one period, the induced velocity at each wing and
//    at its pitot probe l_p ahead along the chord (Eq. 34) and the resulting
//    aerodynamic loads (Eq. 10-14). DIR/timeseries.csv, summary.json,
//    induced_velocity.png, loads.png, wake.vtk (the wake at t = time).
//  - field_map: the induction factors a = u / |u_inf| of the whole wake on a
//    plane grid at t = time (Fig. 7). DIR/field.csv, field.vtk, field.png.
//    With a steady wake (paper T) instead: its far-wake induction at the
//    loop's operating point (sim/steady_orbit_wake.hpp), no wake.vtk.
//  - wake_buildup: the wake marched from a vortex-free start (sim/wake_marcher.hpp)
//    beside the periodic wake, as DUST's build-up in Fig. 6. DIR/buildup.csv,
//    buildup.png, summary.json (with the last period's largest difference),
//    and the wake over time as a VTK series (wake.pvd, wake_series/).
// The trajectory CSV has the header t,x1,y1,z1,CL1,psi1[,x2,y2,z2,CL2,psi2]
// and, with `anchor: moving`, xa,ya,za (the point each tether direction e_r
// points away from, e.g. the dual kite's junction node).

#include <filesystem>
#include <string>

#include "kitewake/commands/stage.hpp"
#include "kitewake/config/scenario.hpp"
#include "kitewake/io/csv.hpp"

namespace kitewake {

// What a run computed, for callers in code (the Python module): the mode's
// table as written to its CSV file and summary.json's text; filled also when
// a time-marching run fails part way (its rows up to then).
struct SimulateResult {
  std::string mode;
  std::string table_file;  // "timeseries.csv", "field.csv" or "buildup.csv"
  NumberTable table;
  std::string summary_json;
};

KITEWAKE_API ParameterSpec simulate_spec();
// The components a mode needs (wake and convection for the orbit's modes),
// as rules of the scenario spec.
KITEWAKE_API void simulate_scenario_rules(ParameterSpec& scenario);

// Stage::check returns once the mode's keys are checked, the components
// created and the orbit (or the initial state and controls) read.
KITEWAKE_API void run_simulate(const Scenario& scenario, const std::filesystem::path& out_dir,
                               Stage stage = Stage::run, SimulateResult* result = nullptr);

}  // namespace kitewake
