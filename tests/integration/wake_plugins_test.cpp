// The wake plugins through the registry, as a user composes them.
#include <gtest/gtest.h>

#include <random>

#include "kitewake/config/yaml_config.hpp"
#include "kitewake/interfaces/wake_model.hpp"
#include "kitewake/plugin/registry.hpp"

using namespace kitewake;

namespace {
struct Wakes {
  PluginRegistry registry;
  Wakes() { registry.discover(plugin_search_path()); }
  std::shared_ptr<ElementWakeModel> make(const std::string& yaml) {
    ParameterSpec slot("test");
    slot.component("wake", ComponentKind::wake, "", "wake");
    const Parameters p = load_yaml_text(yaml, "test.yaml", slot, registry);
    return registry.create_as<ElementWakeModel>(p.get_component("wake"), ComponentKind::wake,
                                                "element wake");
  }
};

// Every velocity of `a` and `b` over random elements, points and tags.
void expect_identical(const ElementWakeModel& a, const ElementWakeModel& b) {
  std::mt19937_64 g(7);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int k = 0; k < 200; ++k) {
    Vec3<double> n{u(g), u(g), u(g)};
    n = n / norm(n);
    Vec3<double> c = cross(n, Vec3<double>{u(g), u(g), u(g)});
    c = c / norm(c);
    const WakeElement<double> e{{10 * u(g), 10 * u(g), 100 + 10 * u(g)}, 20 + 5 * u(g), n, c, 30};
    const Vec3<double> q{60 * u(g), 60 * u(g), 100 + 60 * u(g)};
    const ElementTag tag{2.0 + 2.0 * u(g), k % 2 == 0};
    ASSERT_EQ(a.element_form(tag), b.element_form(tag)) << "age " << tag.age << " own " << tag.own_wake;
    const auto ua = a.element_velocity(q, e, tag), ub = b.element_velocity(q, e, tag);
    EXPECT_EQ(ua.x, ub.x);
    EXPECT_EQ(ua.y, ub.y);
    EXPECT_EQ(ua.z, ub.z);
  }
}
}  // namespace

TEST(HybridWake, EqualsTheLoopWakeForInfiniteLoopTimes) {
  Wakes w;
  // paper B Eq. 28 with T_A = T_B = infinity is Eq. 19 with loops throughout.
  expect_identical(*w.make("wake: {type: hybrid, near_wake_time: 1.0}"),
                   *w.make("wake: {type: vortex_loop, near_wake_time: 1.0}"));
}

TEST(HybridWake, EqualsTheDipoleWakeForTaEqualToTAndTbZero) {
  Wakes w;
  expect_identical(
      *w.make("wake: {type: hybrid, near_wake_time: 1.0, own_loop_time: 1.0, other_loop_time: 0}"),
      *w.make("wake: {type: vortex_dipole, near_wake_time: 1.0}"));
}

TEST(HybridWake, SwitchesFormByAgeAndOrigin) {
  Wakes w;
  auto h = w.make("wake: {type: hybrid, near_wake_time: 1, own_loop_time: 3, other_loop_time: 2}");
  EXPECT_EQ(h->element_form({0.5, true}), ElementForm::ignored);
  EXPECT_EQ(h->element_form({2.0, true}), ElementForm::loop);
  EXPECT_EQ(h->element_form({3.0, true}), ElementForm::dipole);
  EXPECT_EQ(h->element_form({0.5, false}), ElementForm::loop);
  EXPECT_EQ(h->element_form({2.5, false}), ElementForm::dipole);
  EXPECT_THROW(w.make("wake: {type: hybrid, near_wake_time: 2, own_loop_time: 1}"), InputError);
}

TEST(Shedding, PaperBEquation30CirculationAndFrame) {
  // Gamma = 2 b / (pi AR e) C_L |u_a|, e_c along u_a, e_n along the lift,
  // width = separation factor x b.
  Wakes w;
  auto m = w.make("wake: {type: vortex_dipole, separation_factor: 0.8}");
  SheddingInput<double> in;
  in.wing_position = {1, 2, 3};
  in.apparent_wind = {60, 0, 80};  // |u_a| = 100
  in.lift_direction = {-0.8, 0, 0.6};
  in.lift_coefficient = 0.9;
  in.span = 40;
  in.aspect_ratio = 10;
  in.span_efficiency = 0.75;
  const auto e = m->shed(in);
  EXPECT_DOUBLE_EQ(e.circulation, 2 * 40 / (std::numbers::pi * 10 * 0.75) * 0.9 * 100);
  EXPECT_DOUBLE_EQ(e.width, 32);
  EXPECT_DOUBLE_EQ(e.chord.x, 0.6);
  EXPECT_DOUBLE_EQ(e.chord.z, 0.8);
  EXPECT_NEAR(e.normal.x, -0.8, 1e-15);
  EXPECT_NEAR(e.normal.z, 0.6, 1e-15);
  EXPECT_EQ(e.position.y, 2);
}
