#pragma once
// Internal to the conformance kit: the per-kind checks and their helpers.

#include <gtest/gtest.h>

#include <functional>
#include <memory>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "kitewake/plugin/registry.hpp"
#include "kitewake/testing/conformance.hpp"
#include "kitewake/testing/derivative_check.hpp"

namespace kitewake::testing::detail {

// Registers one test "<suite>.<name>" running `body`.
void add_test(const std::string& suite, const std::string& name, std::function<void()> body);

// Creates the plugin of `record` from its example parameters.
std::shared_ptr<Component> create_example(const PluginRegistry& registry, const PluginRecord& record);

// A parameter set a plugin is checked at: the example parameters with some
// keys overridden (YAML text).
struct ParameterVariant {
  std::string label;
  std::vector<std::pair<std::string, std::string>> overrides;
  bool authors = false;  // passed by the plugin's author: must construct
};

// The sets that reach every form of a plugin: the defaults; each other choice
// of every enumeration and the other value of every boolean, one at a time;
// for wakes, the element-age parameters at staggered finite values.
std::vector<ParameterVariant> parameter_variants(const PluginRecord& record);

std::shared_ptr<Component> create_variant(const PluginRegistry& registry, const PluginRecord& record,
                                          const ParameterVariant& variant);

// Runs `check` on the plugin built at each variant (labelled in failures);
// variants the plugin's constructor rejects are noted and skipped.
void for_each_variant(const PluginRegistry& registry, const PluginRecord& record,
                      const std::function<void(const Component&, const ParameterVariant&)>& check);

// Fails the current test with the report's failures, if any.
void expect_ok(const DerivativeReport& report, const std::string& where);

// A fixed seed per check, the same for every plugin: a failure reproduces,
// and a plugin passes or fails whatever its name.
std::mt19937_64 rng_for(const std::string& check);

void register_wake_checks(const PluginRegistry& registry, const PluginRecord& record, const std::string& suite);
void register_convection_checks(const PluginRegistry& registry, const PluginRecord& record, const std::string& suite);
void register_dynamics_checks(const PluginRegistry& registry, const PluginRecord& record, const std::string& suite);
void register_solver_checks(const PluginRegistry& registry, const PluginRecord& record, const std::string& suite);

}  // namespace kitewake::testing::detail
