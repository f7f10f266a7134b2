#include "kitewake/testing/conformance.hpp"

#include <algorithm>
#include <functional>

#include "checks.hpp"
#include "kitewake/config/yaml_config.hpp"

namespace kitewake::testing {

Parameters example_parameters(const ParameterSpec& spec, const PluginRegistry& registry) {
  // The YAML loader fills defaults (nested components included); required
  // keys get their examples, written as YAML so they pass the same checks.
  std::string yaml = "{";
  bool first = true;
  for (const auto& d : spec.entries()) {
    if (!d.required() || !d.example) continue;
    yaml += (first ? "" : ", ") + d.name + ": " + to_string(*d.example);
    first = false;
  }
  yaml += "}";
  return load_yaml_text(yaml, "(example parameters)", spec, registry);
}

namespace detail {

namespace {
class FunctionTest : public ::testing::Test {
 public:
  explicit FunctionTest(std::function<void()> body) : body_(std::move(body)) {}
  void TestBody() override { body_(); }

 private:
  std::function<void()> body_;
};
}  // namespace

void add_test(const std::string& suite, const std::string& name, std::function<void()> body) {
  ::testing::RegisterTest(suite.c_str(), name.c_str(), nullptr, nullptr, __FILE__, __LINE__,
                          [body]() -> ::testing::Test* { return new FunctionTest(body); });
}

std::shared_ptr<Component> create_example(const PluginRegistry& registry, const PluginRecord& record) {
  ComponentConfig c;
  c.type = record.descriptor.name;
  c.slot = std::string(to_string(record.descriptor.kind));
  c.parameters = std::make_shared<Parameters>(example_parameters(record.descriptor.spec, registry));
  return registry.create(c, record.descriptor.kind);
}

void expect_ok(const DerivativeReport& report, const std::string& where) {
  for (const auto& f : report.failures) ADD_FAILURE() << where << ": " << f;
}

std::mt19937_64 rng_for(const std::string& plugin, const std::string& check) {
  return std::mt19937_64(std::hash<std::string>{}(plugin + "/" + check) & 0xffffffffu);
}

}  // namespace detail

void register_conformance_tests(const PluginRegistry& registry, const std::vector<std::string>& only) {
  using namespace detail;
  for (const auto& rec : registry.records()) {
    const auto& d = rec.descriptor;
    if (!only.empty() && std::find(only.begin(), only.end(), d.name) == only.end()) continue;
    const std::string suite = std::string(to_string(d.kind)) + "/" + d.name;
    const PluginRecord* r = &rec;
    const PluginRegistry* reg = &registry;
    add_test(suite, "spec_is_well_formed", [r] {
      for (const auto& p : r->descriptor.spec.problems()) ADD_FAILURE() << p;
      EXPECT_FALSE(r->descriptor.summary.empty()) << "the plugin has no summary";
      EXPECT_FALSE(r->descriptor.version.empty()) << "the plugin has no version";
    });
    add_test(suite, "constructs_from_defaults", [r, reg] {
      std::shared_ptr<Component> c;
      ASSERT_NO_THROW(c = create_example(*reg, *r));
      ASSERT_TRUE(c);
      EXPECT_EQ(c->kind(), r->descriptor.kind);
      EXPECT_EQ(c->identity().name, r->descriptor.name);
    });
    switch (d.kind) {
      case ComponentKind::wake: register_wake_checks(registry, rec, suite); break;
      case ComponentKind::convection: register_convection_checks(registry, rec, suite); break;
      case ComponentKind::dynamics: register_dynamics_checks(registry, rec, suite); break;
      case ComponentKind::solver: register_solver_checks(registry, rec, suite); break;
    }
  }
}

}  // namespace kitewake::testing
