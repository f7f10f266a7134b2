#pragma once
// Strict YAML loading (Drake's lesson): a file is validated against a
// ParameterSpec and every error of the file is reported together, one line
// each, as "file:line:column: key: reason". Unknown keys get the nearest valid
// key; wrong types, values out of range, missing required keys, unknown plugin
// types and duplicate keys are errors. Nested components are chosen with
// `type:` and validated against that plugin's own spec. yaml-cpp stays inside
// the framework: plugins only ever see Parameters.

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "kitewake/core/export.hpp"
#include "kitewake/params/parameter_spec.hpp"
#include "kitewake/params/value.hpp"

namespace kitewake {

class PluginRegistry;

// Validates YAML text against `spec`. `file` names the source in messages.
// Throws InputError with all problems found.
KITEWAKE_API Parameters load_yaml_text(const std::string& text, const std::string& file,
                                       const ParameterSpec& spec, const PluginRegistry& registry);
KITEWAKE_API Parameters load_yaml_file(const std::filesystem::path& file, const ParameterSpec& spec,
                                       const PluginRegistry& registry);
// A plugin's parameters at their defaults, required keys at their examples,
// then `overrides` (key, YAML text), through the same validation: what the
// docs and the conformance kit build a plugin from.
KITEWAKE_API Parameters example_parameters_with(const ParameterSpec& spec, const PluginRegistry& registry,
                                                const std::vector<std::pair<std::string, std::string>>& overrides,
                                                const std::string& label);

}  // namespace kitewake
