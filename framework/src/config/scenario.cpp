#include "kitewake/config/scenario.hpp"

#include <fmt/format.h>

#include "kitewake/commands/optimize.hpp"
#include "kitewake/commands/probe.hpp"
#include "kitewake/commands/simulate.hpp"
#include "kitewake/commands/steady.hpp"

#include <yaml-cpp/yaml.h>

#include <fstream>
#include <sstream>

namespace fs = std::filesystem;

namespace kitewake {

const ParameterSpec& scenario_spec() {
  static const ParameterSpec spec = [] {
    ParameterSpec s("A kitewake scenario: plugins, components and the settings of each command.");
    s.string_vector("plugin_path", {},
                    "Extra directories searched for plugin libraries before KITEWAKE_PLUGIN_PATH "
                    "and the built-in directory; relative to this file.");
    s.string_vector("plugin_libraries", {},
                    "Plugin library files to load explicitly (a bare name is looked for in the "
                    "search path; relative paths are relative to this file).");
    s.component("dynamics", ComponentKind::dynamics, "", "The kite dynamics model.");
    s.component("wake", ComponentKind::wake, "", "The wake representation.");
    s.component("convection", ComponentKind::convection, "", "The wake convection law.");
    s.component("solver", ComponentKind::solver, "", "The NLP backend.");
    s.section("probe", probe_spec(), "Settings of `kitewake probe`.");
    s.section("steady", steady_spec(), "Settings of `kitewake steady`.");
    s.section("simulate", simulate_spec(), "Settings of `kitewake simulate`.");
    s.section("optimize", optimize_spec(), "Settings of `kitewake optimize`.");
    return s;
  }();
  return spec;
}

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

Scenario load_scenario(const fs::path& file, const std::vector<fs::path>& extra_dirs) {
  std::ifstream in(file);
  if (!in) throw InputError(file.string() + ": cannot open file");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();

  YAML::Node root;
  try {
    root = YAML::Load(text);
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
  for (const auto& lib : raw_list(root, "plugin_libraries")) {
    const fs::path p(lib);
    sc.registry->load_library(p.has_parent_path() && !p.is_absolute() ? base / p : p, search);
  }
  sc.registry->discover(search);
  for (const auto& w : sc.registry->warnings()) fmt::print(stderr, "kitewake: warning: {}\n", w);
  sc.root = load_yaml_text(text, file.string(), scenario_spec(), *sc.registry);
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
