// Fuzz target: a scenario file's text through the loader (YAML, the schema,
// each section's keys) and `kitewake check`'s path (every component
// constructed from its plugin, each command's own checks: data files, the
// NLPs optimize would build). For any text the program succeeds or throws an
// InputError whose every line starts with where the problem is
// (fuzz_support.hpp); anything else (a crash, a sanitizer report, another
// exception, a hang) is a finding. The text is read as a file in models/, so
// that a seed's relative data files (trajectories, points) resolve as there.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>

#include "fuzz_support.hpp"
#include "kitewake/commands/command_table.hpp"
#include "kitewake/core/error.hpp"

#ifndef KITEWAKE_FUZZ_MODELS_DIR
#error "KITEWAKE_FUZZ_MODELS_DIR: the models directory (tests/fuzz/CMakeLists.txt)"
#endif

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  kitewake::fuzz::hold_plugins_loaded();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const std::filesystem::path file = std::filesystem::path(KITEWAKE_FUZZ_MODELS_DIR) / "fuzzed_scenario.yaml";
  try {
    const kitewake::Scenario scenario = kitewake::load_scenario_from_text(text, file);
    kitewake::check_scenario(scenario);
  } catch (const kitewake::InputError& e) {
    kitewake::fuzz::require_located(e.what());
  }
  return 0;  // any other exception leaves this function: libFuzzer reports it
}
