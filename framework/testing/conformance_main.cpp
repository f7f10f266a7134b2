// kitewake-conformance [--plugin-path DIR]... [--plugin NAME]...
//                      [--parameters 'NAME KEY=VALUE...']... [--list-parameter-sets] [gtest flags]
//
// Loads the plugins found (the given directories first, then the usual search
// path) and runs the conformance kit over each of them. A library that cannot
// be loaded is an error here (exit 2): the kit would otherwise pass without
// the plugin it was run for.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

#include "kitewake/core/error.hpp"
#include "kitewake/testing/conformance.hpp"

namespace {
// "NAME KEY=VALUE KEY=VALUE": one extra parameter set of plugin NAME, each
// VALUE in YAML (a list without spaces: [1,2]).
kitewake::testing::ParameterSet parse_set(const std::string& text) {
  std::istringstream in(text);
  kitewake::testing::ParameterSet set;
  set.label = "--parameters '" + text + "'";
  in >> set.plugin;
  for (std::string kv; in >> kv;) {
    const auto eq = kv.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == kv.size())
      throw kitewake::InputError("kitewake-conformance: --parameters '" + text + "': '" + kv +
                                 "' is not KEY=VALUE");
    set.values.emplace_back(kv.substr(0, eq), kv.substr(eq + 1));
  }
  if (set.plugin.empty() || set.values.empty())
    throw kitewake::InputError("kitewake-conformance: --parameters '" + text +
                               "': expected 'NAME KEY=VALUE...', e.g. 'hybrid core_radius=2'");
  return set;
}
}  // namespace

int main(int argc, char** argv) {
  std::vector<std::filesystem::path> dirs;
  std::vector<std::string> only;
  std::vector<std::string> sets;
  bool list_sets = false;
  std::vector<char*> rest{argv[0]};
  bool own_dirs_only = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if ((a == "--plugin-path" || a == "--plugin" || a == "--parameters") && i + 1 < argc) {
      if (a == "--plugin") only.emplace_back(argv[++i]);
      else if (a == "--parameters") sets.emplace_back(argv[++i]);
      else dirs.emplace_back(argv[++i]);
    } else if (a == "--list-parameter-sets") {
      list_sets = true;
    } else if (a == "--only-plugin-path") {
      own_dirs_only = true;  // do not search KITEWAKE_PLUGIN_PATH and the built-in directory
    } else if (a == "--help" || a == "-h") {
      std::printf(
          "usage: kitewake-conformance [--plugin-path DIR]... [--only-plugin-path] [--plugin NAME]...\n"
          "                            [--parameters 'NAME KEY=VALUE...']... [--list-parameter-sets]\n"
          "                            [gtest flags]\n"
          "Runs the kitewake conformance kit over every plugin found; --parameters adds a parameter\n"
          "set of plugin NAME to the ones the kit checks (values in YAML); --list-parameter-sets\n"
          "prints the sets each plugin is checked at and exits.\n\n");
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
    for (const auto& w : registry.warnings()) std::fprintf(stderr, "kitewake-conformance: warning: %s\n", w.c_str());
    if (!registry.failures().empty()) {
      for (const auto& f : registry.failures()) std::fprintf(stderr, "kitewake-conformance: %s\n", f.message.c_str());
      return 2;
    }
    if (registry.records().empty()) {
      std::fprintf(stderr, "kitewake-conformance: no plugins found\n");
      return 2;
    }
    for (const auto& name : only)
      if (!registry.find(name)) throw kitewake::InputError("kitewake-conformance: --plugin " + name + ": no plugin of that name");
    std::vector<kitewake::testing::ParameterSet> extra;
    for (const auto& text : sets) extra.push_back(parse_set(text));
    kitewake::testing::register_conformance_tests(registry, only, extra);
    if (list_sets) {
      for (const auto& r : registry.records()) {
        if (!only.empty() && std::find(only.begin(), only.end(), r.descriptor.name) == only.end()) continue;
        for (const auto& label : kitewake::testing::parameter_set_labels(r))
          std::printf("%s: %s\n", r.descriptor.name.c_str(), label.c_str());
      }
      return 0;
    }
  } catch (const kitewake::InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
  return RUN_ALL_TESTS();
}
