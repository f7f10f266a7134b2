#pragma once
// The conformance kit: one suite per interface kind, run over every plugin a
// registry holds, so a new plugin gets the checks for free.
//
// Every plugin: a well-formed parameter spec; constructs from its defaults
// (and the examples of required keys).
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

#include <string>
#include <vector>

#include "kitewake/core/export.hpp"
#include "kitewake/plugin/registry.hpp"

namespace kitewake::testing {

// The parameters a plugin gets from its spec's defaults and examples alone.
KITEWAKE_API Parameters example_parameters(const ParameterSpec& spec, const PluginRegistry& registry);

// Registers GoogleTest cases "<kind>/<plugin>.<check>" for every plugin in
// `registry` whose name is in `only` (all if empty). The registry must outlive
// the test run.
void register_conformance_tests(const PluginRegistry& registry, const std::vector<std::string>& only = {});

}  // namespace kitewake::testing
