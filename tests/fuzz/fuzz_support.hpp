#pragma once
// What every fuzz target shares: the promise an input error keeps (each line
// starts with where the problem is), a scratch file for targets whose code
// reads files, and the plugins held loaded for the whole run.
#include <dlfcn.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "kitewake/plugin/registry.hpp"

namespace kitewake::fuzz {

// Each line of an InputError's message starts with an absolute path and a
// colon: the scenario file (then its line and key) or the data file the
// problem is in (then its row). Aborts (a finding) otherwise.
inline void require_located(const std::string& message) {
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

// A directory of this process's own (fuzzers may run in parallel jobs).
inline const std::filesystem::path& scratch_dir() {
  static const std::filesystem::path dir = [] {
    const auto d = std::filesystem::temp_directory_path() / ("kitewake_fuzz_" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d;
  }();
  return dir;
}

// `text` written to scratch_dir()/name; its path.
inline std::filesystem::path write_scratch(const std::string& name, const std::string& text) {
  const auto file = scratch_dir() / name;
  std::ofstream(file, std::ios::binary | std::ios::trunc) << text;
  return file;
}

// Every plugin library held loaded: libFuzzer keeps the coverage counters of
// each instrumented library it has seen, and a plugin unloaded after an
// input (its components gone) would leave them dangling.
inline void hold_plugins_loaded() {
  for (const auto& dir : plugin_search_path()) {
    std::error_code ec;
    for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
      const std::string name = entry.path().filename().string();
      if (name.rfind("kitewake_", 0) == 0 && entry.path().extension() == ".so")
        dlopen(entry.path().c_str(), RTLD_NOW | RTLD_NODELETE);
    }
  }
}

}  // namespace kitewake::fuzz
