// Fuzz target: a sweep file through `kitewake check`'s path for sweeps (the
// file, its cases, every case's scenario loaded and its components
// constructed). The file is read beside links to the shipped models and the
// test configurations, so that a seed's base scenario resolves. An error is
// an InputError whose every line starts with where it is (fuzz_support.hpp).
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>

#include "fuzz_support.hpp"
#include "kitewake/commands/sweep.hpp"
#include "kitewake/core/error.hpp"

#ifndef KITEWAKE_FUZZ_MODELS_DIR
#error "KITEWAKE_FUZZ_MODELS_DIR and KITEWAKE_FUZZ_CONFIGS_DIR (tests/fuzz/CMakeLists.txt)"
#endif

namespace fs = std::filesystem;

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  kitewake::fuzz::hold_plugins_loaded();
  for (const char* dir : {KITEWAKE_FUZZ_CONFIGS_DIR, KITEWAKE_FUZZ_MODELS_DIR})
    for (const auto& entry : fs::directory_iterator(dir)) {
      const fs::path link = kitewake::fuzz::scratch_dir() / entry.path().filename();
      std::error_code ec;
      if (!fs::exists(link, ec)) fs::create_symlink(entry.path(), link, ec);
    }
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const fs::path file =
      kitewake::fuzz::write_scratch("fuzzed_sweep.yaml", std::string(reinterpret_cast<const char*>(data), size));
  try {
    kitewake::check_sweep(file);
  } catch (const kitewake::InputError& e) {
    kitewake::fuzz::require_located(e.what());
  }
  return 0;
}
