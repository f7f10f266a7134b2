// The plugin's own test: its physics against a closed form, with parameters
// other than the defaults, through the registry as kitewake loads it. (The
// conformance kit proves the plumbing; this proves the physics.) Run by
// ctest in the plugin's build directory, which it gets on the command line.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "kitewake/config/yaml_config.hpp"
#include "kitewake/interfaces/wake_model.hpp"
#include "kitewake/plugin/registry.hpp"

namespace {
std::string plugin_dir = ".";

// The plugin built from a scenario snippet, e.g. "{type: smoothed_dipole, smoothing_length: 2.0}".
std::shared_ptr<kitewake::ElementWakeModel> make(kitewake::PluginRegistry& registry, const std::string& config) {
  kitewake::ParameterSpec slot("test");
  slot.component("wake", kitewake::ComponentKind::wake, "", "wake model");
  const kitewake::Parameters p = kitewake::load_yaml_text("wake: " + config, "test.yaml", slot, registry);
  return registry.create_as<kitewake::ElementWakeModel>(p.get_component("wake"), kitewake::ComponentKind::wake,
                                                        "element wake");
}
}  // namespace

TEST(SmoothedDipole, SmoothingLengthGivesTheRegularizedDipoleAtItsCentreAndOnItsAxis) {
  // u = [3 r (r . m) - m (r^2 + delta^2)] / (4 pi (r^2 + delta^2)^(5/2)),
  // m = -Gamma w e_n: at the centre -m / (4 pi delta^3); on the axis at z,
  // (2 z^2 - delta^2) m / (4 pi (z^2 + delta^2)^(5/2)).
  kitewake::PluginRegistry registry;
  registry.discover({plugin_dir});
  const double delta = 2.0, gamma = 25, width = 30;
  const auto wake = make(registry, "{type: smoothed_dipole, smoothing_length: 2.0, near_wake_cutoff: 0.5}");
  const kitewake::Vec3<double> n{0, 0.6, 0.8}, c{1, 0, 0}, q0{5, 5, 100};
  const kitewake::WakeElement<double> e{q0, gamma, n, c, width};
  const kitewake::Vec3<double> m = n * (-gamma * width);
  const kitewake::ElementTag other{3.0, false, kitewake::AgeUnit::seconds};
  const auto centre = wake->element_velocity(q0, e, other);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(centre[k], -m[k] / (4 * std::numbers::pi * delta * delta * delta), 1e-12);
  for (double z : {1.0, 2.0, 8.0}) {
    const auto u = wake->element_velocity(q0 + n * z, e, other);
    const double s2 = z * z + delta * delta;
    const double f = (2 * z * z - delta * delta) / (4 * std::numbers::pi * s2 * s2 * std::sqrt(s2));
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(u[k], f * m[k], 1e-12) << "z = " << z;
  }
  // The near-wake cut-off of 0.5 s: the wing's own wake younger than that is ignored.
  EXPECT_EQ(wake->element_form({0.2, true, kitewake::AgeUnit::seconds}), kitewake::ElementForm::ignored);
  EXPECT_EQ(wake->element_form({0.2, false, kitewake::AgeUnit::periods}), kitewake::ElementForm::dipole);
}

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  if (argc > 1) plugin_dir = argv[1];
  return RUN_ALL_TESTS();
}
