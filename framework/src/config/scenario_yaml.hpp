#pragma once
// A scenario file's YAML tree with its file-valued keys made absolute (the
// plugin_path list and every key its spec declares relative_to_file, in the
// command sections), so that a derived scenario written elsewhere (a sweep
// case, an optimum's replay.yaml) still finds them. Private to the
// framework: yaml-cpp does not reach plugins.

#include <yaml-cpp/yaml.h>

#include <filesystem>

#include "kitewake/params/parameter_spec.hpp"

namespace kitewake {

YAML::Node load_scenario_yaml(const std::filesystem::path& file, const ParameterSpec& scenario_spec);

}  // namespace kitewake
