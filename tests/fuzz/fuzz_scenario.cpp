// Fuzz target: a scenario file's text through the loader (YAML, the schema,
// each section's keys) and `kitewake check`'s path (every component
// constructed from its plugin, each command's own checks: data files, the
// NLPs optimize would build). What the program promises for any text: it
// succeeds, or it throws an InputError whose every line starts with its file;
// anything else (a crash, a sanitizer report, another exception, a hang) is
// a finding. The text is read as a file in models/, so that a seed's
// relative data files (trajectories, points) resolve as they do there.
#include <dlfcn.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "kitewake/commands/command_table.hpp"
#include "kitewake/core/error.hpp"
#include "kitewake/plugin/registry.hpp"

#ifndef KITEWAKE_FUZZ_MODELS_DIR
#error "KITEWAKE_FUZZ_MODELS_DIR: the models directory (tests/fuzz/CMakeLists.txt)"
#endif

// Every plugin library held loaded for the whole run: libFuzzer keeps the
// coverage counters of each instrumented library it has seen, and a plugin
// unloaded after an input (its components gone) would leave them dangling.
extern "C" int LLVMFuzzerInitialize(int*, char***) {
  for (const auto& dir : kitewake::plugin_search_path()) {
    std::error_code ec;
    for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
      const std::string name = entry.path().filename().string();
      if (name.rfind("kitewake_", 0) == 0 && entry.path().extension() == ".so")
        dlopen(entry.path().c_str(), RTLD_NOW | RTLD_NODELETE);
    }
  }
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const std::filesystem::path file = std::filesystem::path(KITEWAKE_FUZZ_MODELS_DIR) / "fuzzed_scenario.yaml";
  try {
    const kitewake::Scenario scenario = kitewake::load_scenario_from_text(text, file);
    kitewake::check_scenario(scenario);
  } catch (const kitewake::InputError& e) {
    // One line per error (the loader reports every one), each starting with
    // where it is: the scenario file (and there the line and key) or a data
    // file it names (and there the row), an absolute path either way (the
    // loader resolves a relative one against the scenario's folder).
    const std::string message = e.what();
    std::size_t start = 0;
    do {
      const std::size_t end = std::min(message.find('\n', start), message.size());
      const std::string line = message.substr(start, end - start);
      const std::size_t colon = line.find(':');
      if (line.empty() || line[0] != '/' || colon == std::string::npos ||
          !std::filesystem::path(line.substr(0, colon)).has_filename()) {
        std::fprintf(stderr, "An error line that does not start with its file:\n%s\n", line.c_str());
        std::abort();
      }
      start = end + 1;
    } while (start < message.size());
  }
  return 0;  // any other exception leaves this function: libFuzzer reports it
}
