#include "kitewake/config/yaml_config.hpp"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>

#include "kitewake/core/error.hpp"
#include "kitewake/core/text.hpp"
#include "kitewake/plugin/registry.hpp"
#include "kitewake/io/input_file.hpp"
#include "yaml_validator.hpp"

namespace kitewake {

Parameters load_yaml_text(const std::string& text, const std::string& file, const ParameterSpec& spec,
                          const PluginRegistry& registry) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(fmt::format("{}:{}:{}: YAML syntax error: {}", file, e.mark.line + 1,
                                 e.mark.column + 1, e.msg));
  }
  Validator v(file, registry);
  Parameters out;
  if (root && !root.IsNull() && !root.IsMap()) {
    v.error(v.where(root), "", "the file must be a map of keys, got " +
                                   std::string(root.IsSequence() ? "a list" : "a single value"));
  } else {
    v.map(root, spec, "", out, false);
  }
  if (!v.errors().empty()) throw InputError(join(v.errors(), "\n"));
  return out;
}

Parameters load_yaml_file(const std::filesystem::path& file, const ParameterSpec& spec,
                          const PluginRegistry& registry) {
  return load_yaml_text(read_input_file(file), file.string(), spec, registry);
}

Parameters example_parameters_with(const ParameterSpec& spec, const PluginRegistry& registry,
                                   const std::vector<std::pair<std::string, std::string>>& overrides,
                                   const std::string& label) {
  std::string yaml = "{";
  bool first = true;
  auto add = [&](const std::string& key, const std::string& text) {
    yaml += (first ? "" : ", ") + key + ": " + text;
    first = false;
  };
  for (const auto& d : spec.entries()) {
    const bool overridden = std::any_of(overrides.begin(), overrides.end(), [&](auto& o) { return o.first == d.name; });
    if (d.required() && d.example && !overridden) add(d.name, to_string(*d.example));
  }
  for (const auto& [key, text] : overrides) add(key, text);
  yaml += "}";
  return load_yaml_text(yaml, label, spec, registry);
}

}  // namespace kitewake
