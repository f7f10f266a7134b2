#include "scenario_yaml.hpp"

#include "kitewake/io/input_file.hpp"

namespace fs = std::filesystem;

namespace kitewake {

YAML::Node load_scenario_yaml(const fs::path& file) {
  YAML::Node root = YAML::Load(read_input_file(file));
  const fs::path dir = fs::absolute(file).parent_path();
  auto absolute = [&](YAML::Node n) {
    if (n && n.IsScalar() && !n.Scalar().empty() && fs::path(n.Scalar()).is_relative())
      n = (dir / n.Scalar()).lexically_normal().string();
  };
  if (root["plugin_path"] && root["plugin_path"].IsSequence())
    for (std::size_t i = 0; i < root["plugin_path"].size(); ++i) absolute(root["plugin_path"][i]);
  if (root["optimize"] && root["optimize"].IsMap()) absolute(root["optimize"]["warm_start"]);
  if (root["simulate"] && root["simulate"].IsMap())
    for (const char* k : {"trajectory", "controls"}) absolute(root["simulate"][k]);
  return root;
}

}  // namespace kitewake
