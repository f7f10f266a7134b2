#include "kitewake/config/scenario_schema.hpp"

#include <stdexcept>

namespace kitewake {

namespace {
struct Sections {
  std::vector<ScenarioSection> list;
  bool used = false;  // scenario_spec() has been built from the list
};
Sections& sections() {
  static Sections s;
  return s;
}
}  // namespace

void register_scenario_section(ScenarioSection section) {
  Sections& s = sections();
  if (s.used)
    throw std::logic_error("scenario section '" + section.name + "' registered after the scenario spec was built");
  s.list.push_back(std::move(section));
}

const ParameterSpec& scenario_spec() {
  static const ParameterSpec spec = [] {
    Sections& sec = sections();
    sec.used = true;
    ParameterSpec s("A kitewake scenario: plugins, components and the settings of each command.");
    s.string_vector("plugin_path", {},
                    "Extra directories searched for plugin libraries before KITEWAKE_PLUGIN_PATH "
                    "and the built-in directory; relative to this file.")
        .relative_to_file();
    s.string_vector("plugin_libraries", {},
                    "Plugin library files to load explicitly (a bare name is looked for in the "
                    "search path; relative paths are relative to this file).");
    s.component("dynamics", ComponentKind::dynamics, "", "The kite dynamics model.");
    s.component("wake", ComponentKind::wake, "", "The wake representation.");
    s.component("convection", ComponentKind::convection, "", "The wake convection law.");
    s.component("solver", ComponentKind::solver, "", "The NLP backend.");
    for (const auto& c : sec.list) {
      if (c.spec) s.section(c.name, c.spec(), "Settings of `kitewake " + c.name + "`.");
      if (c.rules) c.rules(s);
    }
    return s;
  }();
  return spec;
}

Scenario load_scenario(const std::filesystem::path& file, const std::vector<std::filesystem::path>& extra_dirs) {
  return load_scenario_file(file, scenario_spec(), extra_dirs);
}

Scenario load_scenario_from_text(const std::string& text, const std::filesystem::path& file,
                                 const std::vector<std::filesystem::path>& extra_dirs) {
  return load_scenario_text(text, file, scenario_spec(), extra_dirs);
}

}  // namespace kitewake
