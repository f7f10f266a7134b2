#pragma once
// A scenario file's YAML tree with its file-valued keys (plugin_path,
// optimize.warm_start, simulate.trajectory, simulate.controls) made
// absolute, so that a derived scenario written elsewhere (a sweep case, an
// optimum's replay.yaml) still finds them. Private to the framework:
// yaml-cpp does not reach plugins.

#include <yaml-cpp/yaml.h>

#include <filesystem>

namespace kitewake {

YAML::Node load_scenario_yaml(const std::filesystem::path& file);

}  // namespace kitewake
