// The conformance kit over every plugin the build produces: the real plugins
// (next to the framework library) and the test-only examples.
#include <gtest/gtest.h>

#include <cstdio>

#include "kitewake/testing/conformance.hpp"
#include "test_paths.hpp"

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  static kitewake::PluginRegistry registry;
  try {
    registry.discover(kitewake::plugin_search_path({test_paths::example_plugins}));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
  kitewake::testing::register_conformance_tests(registry);
  return RUN_ALL_TESTS();
}
