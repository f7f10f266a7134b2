// Conformance checks for convection-law plugins.

#include "checks.hpp"
#include "kitewake/interfaces/convection_law.hpp"

namespace kitewake::testing::detail {

namespace {
struct Convection {
  const ConvectionLaw* law;
  template <class S>
  std::vector<S> operator()(std::span<const S> x) const {
    ConvectionInput<S> in;
    in.wind = {x[0], x[1], x[2]};
    in.induced = {x[3], x[4], x[5]};
    in.lift_coefficient = x[6];
    in.airspeed = x[7];
    in.aspect_ratio = 10;
    in.span_efficiency = 0.8;
    const Vec3<S> v = law->convection_velocity(in);
    return {v.x, v.y, v.z};
  }
};
}  // namespace

void register_convection_checks(const PluginRegistry& registry, const PluginRecord& record,
                                const std::string& suite) {
  const PluginRecord* r = &record;
  const PluginRegistry* reg = &registry;
  // At every parameter set (each enumeration choice and boolean, one at a time).
  add_test(suite, "velocity_scalar_types_and_derivatives", [r, reg] {
    for_each_variant(*reg, *r, [&](const Component& c, const ParameterVariant& variant) {
      auto* law = dynamic_cast<const ConvectionLaw*>(&c);
      ASSERT_TRUE(law);
      auto g = rng_for("velocity");
      std::uniform_real_distribution<double> u(-1.0, 1.0);
      for (int k = 0; k < 8; ++k) {
        const std::vector<double> x{12 + 4 * u(g), 2 * u(g), 1 * u(g), -3 + 2 * u(g), u(g), u(g),
                                    1 + 0.5 * u(g), 80 + 40 * u(g)};
        expect_ok(check_derivatives(Convection{law}, x), variant.label + ", sample " + std::to_string(k));
      }
    });
  });
}

}  // namespace kitewake::testing::detail
