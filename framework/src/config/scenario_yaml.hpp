#pragma once
// A validated scenario written back as YAML: what the file gave (defaults are
// left to the reader, so a derived file follows the engine's defaults), with
// its file-valued keys already absolute (ParamDecl::file_path), so a derived
// scenario written elsewhere (a sweep case, an optimum's replay.yaml) finds
// them. One representation: the validated Parameters, never the raw file
// again. Private to the framework: yaml-cpp does not reach plugins.

#include <yaml-cpp/yaml.h>

#include "kitewake/config/scenario.hpp"

namespace kitewake {

YAML::Node scenario_node(const Scenario& scenario, const ParameterSpec& scenario_spec);

}  // namespace kitewake
