#include "scenario_yaml.hpp"

#include "kitewake/io/input_file.hpp"

namespace fs = std::filesystem;

namespace kitewake {

YAML::Node load_scenario_yaml(const fs::path& file, const ParameterSpec& spec) {
  YAML::Node root = YAML::Load(read_input_file(file));
  const fs::path dir = fs::absolute(file).parent_path();
  auto absolute = [&](YAML::Node n) {
    if (n && n.IsScalar() && !n.Scalar().empty() && fs::path(n.Scalar()).is_relative())
      n = (dir / n.Scalar()).lexically_normal().string();
  };
  if (root["plugin_path"] && root["plugin_path"].IsSequence())
    for (std::size_t i = 0; i < root["plugin_path"].size(); ++i) absolute(root["plugin_path"][i]);
  // The file-valued keys of the sections, as their specs declare them.
  for (const auto& section : spec.entries()) {
    if (section.type != ParamType::section || !section.section_spec || !root[section.name] ||
        !root[section.name].IsMap())
      continue;
    for (const auto& d : section.section_spec->entries())
      if (d.file_path) absolute(root[section.name][d.name]);
  }
  return root;
}

}  // namespace kitewake
