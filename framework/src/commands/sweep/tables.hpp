#pragma once
// The sweep's tables and figures, from the cases' result files: results.csv
// and results.json (rows in case order, the same for any scheduler; with
// optimize.flat_directions a column flat_NAME per quantity: the objective's
// relative change with it held 5 % off), a cartesian sweep's force plot, and paper B Fig. 11's trade-off (E of Eq. 61
// against the base case beside the CPU time per iteration). Private to the
// commands.

#include <filesystem>
#include <vector>

#include "plan.hpp"

namespace kitewake {

void write_tables(const std::filesystem::path& out, const SweepFile& s, const std::vector<Case>& cases);

}  // namespace kitewake
