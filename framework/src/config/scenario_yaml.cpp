#include "scenario_yaml.hpp"

#include <cmath>

#include "kitewake/plugin/registry.hpp"

namespace kitewake {

namespace {

YAML::Node scalar_node(const OptionValue& v) {
  return std::visit([](const auto& x) { return YAML::Node(x); }, v);
}

YAML::Node real_node(double x) {
  if (std::isinf(x)) return YAML::Node(x > 0 ? ".inf" : "-.inf");
  return YAML::Node(x);
}

YAML::Node map_node(const Parameters& p, const ParameterSpec& spec, const PluginRegistry& registry);

YAML::Node value_node(const Value& v, const ParamDecl& d, const PluginRegistry& registry) {
  if (const auto* x = std::get_if<bool>(&v)) return YAML::Node(*x);
  if (const auto* x = std::get_if<std::int64_t>(&v)) return YAML::Node(*x);
  if (const auto* x = std::get_if<double>(&v)) return real_node(*x);
  if (const auto* x = std::get_if<std::string>(&v)) return YAML::Node(*x);
  if (const auto* x = std::get_if<std::vector<double>>(&v)) {
    YAML::Node n(YAML::NodeType::Sequence);
    for (double e : *x) n.push_back(real_node(e));
    return n;
  }
  if (const auto* x = std::get_if<std::vector<std::string>>(&v)) {
    YAML::Node n(YAML::NodeType::Sequence);
    for (const auto& e : *x) n.push_back(e);
    return n;
  }
  if (const auto* x = std::get_if<ValueLists>(&v)) {
    YAML::Node n(YAML::NodeType::Map);
    for (const auto& [k, values] : *x)
      for (const auto& e : values) n[k].push_back(YAML::Load(e));
    return n;
  }
  if (const auto* x = std::get_if<OptionMap>(&v)) {
    YAML::Node n(YAML::NodeType::Map);
    for (const auto& [k, e] : *x) n[k] = scalar_node(e);
    return n;
  }
  const auto& c = std::get<ComponentConfig>(v);
  YAML::Node n(YAML::NodeType::Map);
  if (d.type == ParamType::component) {
    n["type"] = c.type;
    const PluginRecord* r = registry.find(c.type);
    if (r && c.parameters)
      for (const auto& kv : map_node(*c.parameters, r->descriptor.spec, registry)) n[kv.first] = kv.second;
  } else if (c.parameters && d.section_spec) {
    n = map_node(*c.parameters, *d.section_spec, registry);
  }
  return n;
}

// The keys the file gave, in the spec's order.
YAML::Node map_node(const Parameters& p, const ParameterSpec& spec, const PluginRegistry& registry) {
  YAML::Node n(YAML::NodeType::Map);
  for (const auto& d : spec.entries())
    if (p.contains(d.name) && p.given(d.name)) n[d.name] = value_node(p.at(d.name), d, registry);
  return n;
}

}  // namespace

YAML::Node scenario_node(const Scenario& sc, const ParameterSpec& spec) {
  return map_node(sc.root, spec, *sc.registry);
}

}  // namespace kitewake
