#pragma once
// The conformance kit: one suite per interface kind, run over every plugin a
// registry holds, so a new plugin gets the checks for free.
//
// Every plugin: a well-formed parameter spec; constructs from its defaults
// (and the examples of required keys). Models are checked at several
// parameter sets: the defaults, each other choice of every enumeration and
// boolean, each real of a model at the closed ends of its range (one at a
// time), for wakes the element-age parameters at staggered finite values (so
// that every form, near-wake cut-off, loops, dipoles, is evaluated) and the
// lengths at 3 m, and the sets the author passes; a derivative check covers
// every pair of input chunks of the Hessian and its symmetry.
// Wake (element face), convection, dynamics, steady wake: finite outputs,
// determinism, agreement of double / Dual1 / Dual2 values, first derivatives
// against finite differences, second derivatives against finite differences
// of first derivatives, at seeded random points of the kind's domain.
// Solver: published optima (Hock-Schittkowski problem 71, a closed-form
// equality-constrained quadratic), a status that is not "solved" for an
// infeasible problem, and a failed callback reported, not thrown.
//
// The `kitewake-conformance` executable runs the kit; plugin authors can also
// call register_conformance_tests() from their own GoogleTest main.

#include <set>
#include <string>
#include <utility>
#include <vector>

#include "kitewake/core/export.hpp"
#include "kitewake/interfaces/wake_model.hpp"
#include "kitewake/plugin/registry.hpp"

namespace kitewake::testing {

// The parameters a plugin gets from its spec's defaults and examples alone.
KITEWAKE_API Parameters example_parameters(const ParameterSpec& spec, const PluginRegistry& registry);

// The element forms (loop, dipole, ignored) the element-wake checks reach for
// this plugin, over its parameter variants and the sampled element ages:
// what a plugin's own test can assert to know each of its branches is checked.
std::set<ElementForm> element_forms_sampled(const PluginRegistry& registry, const PluginRecord& record);

// A parameter set of one plugin for the kit to check besides its own: keys
// with YAML values, the rest from the defaults. E.g.
//   {"smoothed_dipole", "a thick core", {{"smoothing_length", "5.0"}}}
struct ParameterSet {
  std::string plugin;
  std::string label;
  std::vector<std::pair<std::string, std::string>> values;
};

// The labels of the parameter sets the kit checks this plugin at (after
// register_conformance_tests, including the author's sets), in order.
std::vector<std::string> parameter_set_labels(const PluginRecord& record);

// Registers GoogleTest cases "<kind>/<plugin>.<check>" for every plugin in
// `registry` whose name is in `only` (all if empty), checked also at the
// `extra` parameter sets of each. The registry must outlive the test run.
void register_conformance_tests(const PluginRegistry& registry, const std::vector<std::string>& only = {},
                                const std::vector<ParameterSet>& extra = {});

}  // namespace kitewake::testing
