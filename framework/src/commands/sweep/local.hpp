#pragma once
// The sweep's cases as local worker processes: at most `workers` at a time,
// each case after its neighbour, each with a share of the cores (a chain that
// leaves one case running gives it every core). Private to the commands.

#include <filesystem>

#include "case.hpp"

namespace kitewake {

// Runs every unfinished case of ctx and returns when all are finished.
void run_local_cases(const SweepContext& ctx, int workers, int cores, const std::filesystem::path& executable);

}  // namespace kitewake
