// The conformance kit over every plugin the build produces: the real plugins
// (next to the framework library) and the test-only examples; and the kit's
// own coverage: every form of every shipped wake plugin is evaluated.
#include <gtest/gtest.h>

#include <cstdio>

#include "kitewake/testing/conformance.hpp"
#include "test_paths.hpp"

namespace {
kitewake::PluginRegistry registry;

std::set<kitewake::ElementForm> forms_of(const std::string& name) {
  for (const auto& r : registry.records())
    if (r.descriptor.name == name) return kitewake::testing::element_forms_sampled(registry, r);
  ADD_FAILURE() << "no plugin named " << name;
  return {};
}
}  // namespace

TEST(ConformanceKit, ReachesEveryElementFormOfTheShippedWakes) {
  // Paper B Eq. 19 and 28: hybrid ignores its own near wake, has loops up to
  // T_A (own) and T_B (other) and dipoles beyond; the single-form wakes have
  // their form and the near-wake cut-off. At the defaults (T = 0, T_A = T_B =
  // inf) hybrid has no dipole and nothing is ignored.
  using F = kitewake::ElementForm;
  EXPECT_EQ(forms_of("hybrid"), (std::set<F>{F::ignored, F::loop, F::dipole}));
  EXPECT_EQ(forms_of("vortex_loop"), (std::set<F>{F::ignored, F::loop}));
  EXPECT_EQ(forms_of("vortex_dipole"), (std::set<F>{F::ignored, F::dipole}));
}

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  try {
    registry.discover(kitewake::plugin_search_path({test_paths::example_plugins}));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
  // The pumping cycle's model (models/single_kite_pumping.yaml): reeling,
  // with every optional path constraint (the force and airspeed limits) and
  // a fixed tether diameter, which no range end of a single key reaches.
  kitewake::testing::register_conformance_tests(
      registry, {}, {{"single_kite", "pumping limits (models/single_kite_pumping.yaml)",
                      {{"reeling", "true"}, {"tether_diameter", "0.002"}, {"tether_force_min", "50"},
                       {"tether_force_max", "1800"}, {"airspeed_min", "10"}, {"airspeed_max", "32"},
                       {"wind_profile", "power"}, {"guess_reel_stroke", "150"}}}});
  return RUN_ALL_TESTS();
}
