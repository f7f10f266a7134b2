#pragma once
// The keys of a scenario file: plugin paths, the component slots and one
// section per command. Each command brings its section (its spec and the
// rules across the scenario's keys that it needs) by registering it once,
// from the command table (commands/command_table.cpp); whatever reads a
// scenario (the CLI, check, the sweep's cases, an optimum's replay, Python)
// reads it here, below the commands.

#include <filesystem>
#include <string>
#include <vector>

#include "kitewake/config/scenario.hpp"

namespace kitewake {

struct ScenarioSection {
  std::string name;                                // the section's key, e.g. "optimize"
  ParameterSpec (*spec)() = nullptr;               // its keys
  void (*rules)(ParameterSpec& scenario) = nullptr;  // rules across the scenario's keys (nullptr: none)
};

// Adds a command's section. Every section is registered before the first
// scenario_spec() (the command table does so when the library loads); one
// registered later is a programming error (std::logic_error).
KITEWAKE_API void register_scenario_section(ScenarioSection section);

KITEWAKE_API const ParameterSpec& scenario_spec();

// load_scenario_file against scenario_spec().
KITEWAKE_API Scenario load_scenario(const std::filesystem::path& file,
                                    const std::vector<std::filesystem::path>& extra_dirs = {});
// load_scenario_text against scenario_spec().
KITEWAKE_API Scenario load_scenario_from_text(const std::string& text, const std::filesystem::path& file,
                                              const std::vector<std::filesystem::path>& extra_dirs = {});

}  // namespace kitewake
