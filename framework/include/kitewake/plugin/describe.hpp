#pragma once
// The one generator of a plugin's parameter documentation: `kitewake describe
// NAME` prints it and docs/plugins/NAME.md is written by it.

#include <string>
#include <vector>

#include "kitewake/core/export.hpp"
#include "kitewake/params/parameter_spec.hpp"

namespace kitewake {

struct PluginDescriptor;

// Markdown page for one plugin (title, summary, parameter table, sections).
// `carried`: the settings an instance at the defaults carries as parameters
// (what optimize.sensitivities can name), listed in their own section.
KITEWAKE_API std::string describe_markdown(const PluginDescriptor& plugin,
                                           const std::vector<std::string>& carried = {});
// The parameter table of a spec, with nested sections after it.
KITEWAKE_API std::string spec_markdown(const ParameterSpec& spec, const std::string& prefix = "");

}  // namespace kitewake
