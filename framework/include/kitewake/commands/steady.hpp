#pragma once
// `kitewake steady FILE.yaml --out DIR`: the glide ratio of a wing on a
// steady circular orbit for given AR, kappa_0, C_D0 over a list or range of
// C_L. With a `wake:` (a steady wake model) the scenario's model:
// DIR/steady.csv with the header CL,G_straight,G,lambda0,a_z,a_r. Without
// one, paper T's comparison (Fig. 15, B1-B7) of its closures and Gaunaa's far
// wake: the header
//   CL,G_straight,G_explicit,G_implicit,G_implicit_exact,G_gaunaa,lambda0_implicit,a_z,a_r
// (a_z, a_r of the implicit closure with the fits). DIR/glide_ratio.png, and,
// when the file gives published reference points, DIR/reference.csv with the
// models beside them.

#include <filesystem>
#include <string>
#include <vector>

#include "kitewake/commands/stage.hpp"
#include "kitewake/config/scenario.hpp"
#include "kitewake/io/csv.hpp"

namespace kitewake {

KITEWAKE_API ParameterSpec steady_spec();
// The scenario's rules for steady's wake: a steady model, no convection law.
KITEWAKE_API void steady_scenario_rules(ParameterSpec& scenario);

// Stage::check returns once the lift coefficients and the models are built.
// `table`, if given, receives steady.csv's rows (one per C_L) (those computed before a
// failure too).
KITEWAKE_API void run_steady(const Scenario& scenario, const std::filesystem::path& out_dir,
                             Stage stage = Stage::run, NumberTable* table = nullptr);

}  // namespace kitewake
