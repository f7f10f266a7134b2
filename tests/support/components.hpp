#pragma once
// Components from a YAML snippet with the slots wake, convection, dynamics and
// solver, created through the real plugin registry (for tests and benchmarks).

#include <memory>
#include <string>

#include "kitewake/config/yaml_config.hpp"
#include "kitewake/plugin/registry.hpp"

namespace kitewake::testing {

struct YamlComponents {
  PluginRegistry registry;
  Parameters p;
  explicit YamlComponents(const std::string& yaml) {
    registry.discover(plugin_search_path());
    ParameterSpec s("components");
    s.component("wake", ComponentKind::wake, "", "wake model");
    s.component("convection", ComponentKind::convection, "", "convection law");
    s.component("dynamics", ComponentKind::dynamics, "", "kite dynamics");
    s.component("solver", ComponentKind::solver, "", "NLP backend");
    p = load_yaml_text(yaml, "components.yaml", s, registry);
  }
  template <class I>
  std::shared_ptr<I> make(const char* slot, ComponentKind k) {
    return registry.create_as<I>(p.get_component(slot), k, slot);
  }
};

}  // namespace kitewake::testing
