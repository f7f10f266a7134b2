// kitewake-conformance [--plugin-path DIR]... [--plugin NAME]... [gtest flags]
//
// Loads the plugins found (the given directories first, then the usual search
// path) and runs the conformance kit over each of them.

#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "kitewake/core/error.hpp"
#include "kitewake/testing/conformance.hpp"

int main(int argc, char** argv) {
  std::vector<std::filesystem::path> dirs;
  std::vector<std::string> only;
  std::vector<char*> rest{argv[0]};
  bool own_dirs_only = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if ((a == "--plugin-path" || a == "--plugin") && i + 1 < argc) {
      if (a == "--plugin") only.emplace_back(argv[++i]);
      else dirs.emplace_back(argv[++i]);
    } else if (a == "--only-plugin-path") {
      own_dirs_only = true;  // do not search KITEWAKE_PLUGIN_PATH and the built-in directory
    } else if (a == "--help" || a == "-h") {
      std::printf(
          "usage: kitewake-conformance [--plugin-path DIR]... [--only-plugin-path] [--plugin NAME]... "
          "[gtest flags]\nRuns the kitewake conformance kit over every plugin found.\n\n");
      rest.push_back(argv[i]);
    } else {
      rest.push_back(argv[i]);
    }
  }
  int n = static_cast<int>(rest.size());
  rest.push_back(nullptr);  // GoogleTest, like main, expects argv[argc] == nullptr
  ::testing::InitGoogleTest(&n, rest.data());
  kitewake::PluginRegistry registry;
  try {
    registry.discover(own_dirs_only ? dirs : kitewake::plugin_search_path(dirs));
  } catch (const kitewake::InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
  if (registry.records().empty()) {
    std::fprintf(stderr, "kitewake-conformance: no plugins found\n");
    return 2;
  }
  kitewake::testing::register_conformance_tests(registry, only);
  return RUN_ALL_TESTS();
}
