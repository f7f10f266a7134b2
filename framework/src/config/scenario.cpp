#include "kitewake/config/scenario.hpp"

#include <fmt/format.h>

#include "kitewake/core/error.hpp"
#include "kitewake/io/input_file.hpp"

#include <yaml-cpp/yaml.h>

#include <fstream>
#include <sstream>

namespace fs = std::filesystem;

namespace kitewake {

namespace {
// The raw string list under `key`, if present and well-formed; validation
// proper (with messages) happens later, against the whole spec.
std::vector<std::string> raw_list(const YAML::Node& root, const char* key) {
  std::vector<std::string> out;
  if (!root.IsMap()) return out;
  const YAML::Node n = root[key];
  if (!n || !n.IsSequence()) return out;
  for (const auto& e : n)
    if (e.IsScalar()) out.push_back(e.Scalar());
  return out;
}
}  // namespace

Scenario load_scenario_file(const fs::path& file, const ParameterSpec& spec, const std::vector<fs::path>& extra_dirs) {
  return load_scenario_text(read_input_file(file), file, spec, extra_dirs);
}

Scenario load_scenario_text(const std::string& text, const fs::path& file, const ParameterSpec& spec,
                            const std::vector<fs::path>& extra_dirs) {
  YAML::Node root;
  bool parsed = false;
  try {
    root = YAML::Load(text);
    parsed = true;
  } catch (const YAML::Exception&) {
    // load_yaml_text reports the syntax error with its position.
  }
  const fs::path base = fs::absolute(file).parent_path();
  std::vector<fs::path> config_dirs(extra_dirs.begin(), extra_dirs.end());
  for (const auto& d : raw_list(root, "plugin_path"))
    config_dirs.push_back(fs::path(d).is_absolute() ? fs::path(d) : base / d);

  Scenario sc;
  sc.file = file;
  sc.registry = std::make_shared<PluginRegistry>();
  const auto search = plugin_search_path(config_dirs);
  const YAML::Node libraries = root.IsMap() ? root["plugin_libraries"] : YAML::Node();
  if (libraries && libraries.IsSequence())
    for (const auto& entry : libraries) {
      if (!entry.IsScalar()) continue;  // the schema reports it
      const fs::path p(entry.Scalar());
      try {
        sc.registry->load_library(p.has_parent_path() && !p.is_absolute() ? base / p : p, search);
      } catch (const PluginError& e) {  // where in the file the library was asked for
        throw PluginError(fmt::format("{}:{}:{}: plugin_libraries: {}", file.string(), entry.Mark().line + 1,
                                      entry.Mark().column + 1, e.what()));
      }
    }
  sc.registry->discover(search);
  for (const auto& w : sc.registry->warnings()) fmt::print(stderr, "kitewake: warning: {}\n", w);
  // An empty file (or one of comments only) configures nothing: every command
  // would reject it, so the loader does, and `check` with it.
  if (parsed && (!root || root.IsNull()))
    throw InputError(file.string() + ": the file is empty; a scenario names its components (dynamics, wake, "
                                     "convection, solver) and the sections of the commands it runs");
  sc.root = load_yaml_text(text, file.string(), spec, *sc.registry);
  return sc;
}

std::vector<std::string> construct_components(const Scenario& sc) {
  std::vector<std::string> parts;
  for (auto kind : {ComponentKind::dynamics, ComponentKind::wake, ComponentKind::convection, ComponentKind::solver}) {
    const std::string slot(to_string(kind));
    if (!sc.has(slot)) continue;
    sc.registry->create(sc.root.get_component(slot), kind);
    parts.push_back(slot + " = " + sc.root.get_component(slot).type);
  }
  return parts;
}

}  // namespace kitewake
