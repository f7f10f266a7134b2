#pragma once
// The last step of every `simulate` mode: its table and summary.json written
// to the output directory (with the run's CPU time) and handed to a caller in
// code, from one place so the files and the returned result cannot differ.

#include <chrono>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "kitewake/commands/simulate.hpp"

namespace kitewake {

void write_simulate_results(const std::filesystem::path& out, const std::string& table_file, NumberTable table,
                            nlohmann::json& summary, std::chrono::steady_clock::time_point started,
                            SimulateResult* result);

}  // namespace kitewake
