#pragma once
// A scenario file: the YAML a user writes to compose components into a job.
// Its root keys are given by a spec (config/scenario_schema.hpp,
// scenario_spec(), with the sections the commands register): where to find
// plugins, the component slots and one section per command. Loading a scenario finds the
// plugins first (the file may name extra plugin directories) and then
// validates the whole file strictly.

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "kitewake/config/yaml_config.hpp"
#include "kitewake/plugin/registry.hpp"

namespace kitewake {

struct Scenario {
  std::filesystem::path file;
  Parameters root;
  std::shared_ptr<PluginRegistry> registry;

  // Whether the file gives the component slot or the section `key`.
  bool has(const std::string& key) const {
    const ComponentConfig& c = root.get_component(key);
    return !c.type.empty() || c.parameters != nullptr;
  }
};

// Reads `file`, loads the plugins it can use and validates it against
// `spec`. `extra_dirs` (the CLI's --plugin-path) are searched before the
// file's own plugin_path. An empty file is an InputError.
KITEWAKE_API Scenario load_scenario_file(const std::filesystem::path& file, const ParameterSpec& spec,
                                         const std::vector<std::filesystem::path>& extra_dirs = {});
// The same for text that stands for `file` (its messages name `file`, and
// its relative paths are relative to file's directory), e.g. a scenario
// built as a Python dict.
KITEWAKE_API Scenario load_scenario_text(const std::string& text, const std::filesystem::path& file,
                                         const ParameterSpec& spec,
                                         const std::vector<std::filesystem::path>& extra_dirs = {});

// Constructs every component the scenario gives (without running anything),
// which catches what only a plugin can check, e.g. an option its library
// rejects (an InputError). Returns "slot = type" for each.
KITEWAKE_API std::vector<std::string> construct_components(const Scenario& scenario);

}  // namespace kitewake
