#pragma once
// `kitewake probe FILE.yaml --points P.csv --out U.csv`: the induced velocity
// of a configured wake at field points (paper B Sect. 3-4). The wake is either
//  (a) explicit elements, `probe.elements: E.csv` with the header
//      kind,x,y,z,gamma,nx,ny,nz,cx,cy,cz,ds (kind loop or dipole; n = e_n,
//      c = e_c; ds the length weight |u_a| dtau): the sum over elements of
//      u'(p, y_j) ds_j, the discrete form of Eq. 51; or
//  (b) a prescribed periodic trajectory, `probe.trajectory: T.csv` with the
//      header t,x,y,z,CL,psi: the analytic wake of Eq. 18-19 with the
//      scenario's `wake` and `convection` plugins (sim/periodic_wake.hpp).
// P.csv has the header x,y,z; U.csv gets x,y,z,ux,uy,uz.

#include <filesystem>
#include <vector>

#include "kitewake/commands/stage.hpp"
#include "kitewake/config/scenario.hpp"
#include "kitewake/core/vec3.hpp"

namespace kitewake {

KITEWAKE_API ParameterSpec probe_spec();
// The components a trajectory needs (wake and convection), as rules of the scenario spec.
KITEWAKE_API void probe_scenario_rules(ParameterSpec& scenario);

// The induced velocity at each point; paths in the scenario are relative to
// its file. Throws InputError for bad input, RunError for a failed computation.
// Stage::check returns nothing, once the mode, the components and the data
// files (elements or trajectory) are checked.
KITEWAKE_API std::vector<Vec3<double>> probe_velocities(const Scenario& scenario,
                                                        const std::vector<Vec3<double>>& points,
                                                        Stage stage = Stage::run);

// Reads P.csv, computes, writes U.csv atomically.
KITEWAKE_API void run_probe(const Scenario& scenario, const std::filesystem::path& points,
                            const std::filesystem::path& out);

}  // namespace kitewake
