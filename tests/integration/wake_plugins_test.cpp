// The wake plugins through the registry, as a user composes them.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include <fmt/format.h>
#include <random>

#include "components.hpp"
#include "kitewake/config/yaml_config.hpp"
#include "kitewake/interfaces/convection_law.hpp"
#include "kitewake/interfaces/wake_model.hpp"
#include "kitewake/plugin/registry.hpp"
#include "test_paths.hpp"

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
    const ElementTag tag{2.0 + 2.0 * u(g), k % 2 == 0, k % 3 == 0 ? AgeUnit::periods : AgeUnit::seconds};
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
  // Eq. 28's thresholds are read on the consumer's clock: the same forms in
  // seconds (simulate) and in periods (optimize).
  for (const AgeUnit clock : {AgeUnit::seconds, AgeUnit::periods}) {
    EXPECT_EQ(h->element_form({0.5, true, clock}), ElementForm::ignored);
    EXPECT_EQ(h->element_form({2.0, true, clock}), ElementForm::loop);
    EXPECT_EQ(h->element_form({3.0, true, clock}), ElementForm::dipole);
    EXPECT_EQ(h->element_form({0.5, false, clock}), ElementForm::loop);
    EXPECT_EQ(h->element_form({2.5, false, clock}), ElementForm::dipole);
  }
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

TEST(NearConvection, DeficitAlongTheWindWhenTheWindIsNotAlongX) {
  // Paper B Eq. 33, u_conv = u_inf - C_L |u_a| / (pi AR e) e, with e the
  // free-stream direction (`direction: wind`, a wind turned 53 deg off x and
  // rising) or the global x axis (`direction: x`, the formula verbatim).
  kitewake::testing::YamlComponents wind("convection: {type: near, direction: wind}\n");
  kitewake::testing::YamlComponents xaxis("convection: {type: near, direction: x}\n");
  const auto lw = wind.make<ConvectionLaw>("convection", ComponentKind::convection);
  const auto lx = xaxis.make<ConvectionLaw>("convection", ComponentKind::convection);
  ConvectionInput<double> in;
  in.wind = {6, 8, 1.5};
  in.induced = {-1, 2, 3};  // not used by `near`
  in.lift_coefficient = 1.1;
  in.airspeed = 90;
  in.aspect_ratio = 12;
  in.span_efficiency = 0.8;
  const double deficit = 1.1 * 90 / (std::numbers::pi * 12 * 0.8);
  const Vec3<double> e = in.wind / norm(in.wind);
  const Vec3<double> uw = lw->convection_velocity(in), ux = lx->convection_velocity(in);
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(uw[c], in.wind[c] - deficit * e[c], 1e-13);
    EXPECT_NEAR(ux[c], in.wind[c] - (c == 0 ? deficit : 0.0), 1e-13);
  }
  in.wind = {0, 0, 0};
  // No direction to take: a RunError that names the plugin, its file and the function.
  try {
    lw->convection_velocity(in);
    ADD_FAILURE() << "no error";
  } catch (const RunError& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.rfind("plugin 'near' (" + lw->identity().library + "), convection_velocity: near convection: ", 0), 0u)
        << m;
  }
}

TEST(FarConvection, AlongTheWindOnlyIsPaperBsCode) {
  // Eq. 32 (induced: full), u_inf + u_i^f, against paper B's code (facts
  // Sect. 7: rings move along x with dp = u_inf + w_x): with the wind along
  // x, (u_inf + w_x, 0, 0); with a wind off x, the induced velocity's
  // component along the wind, in closed form.
  kitewake::testing::YamlComponents full("convection: far\n");
  kitewake::testing::YamlComponents along("convection: {type: far, induced: along_wind}\n");
  const auto lf = full.make<ConvectionLaw>("convection", ComponentKind::convection);
  const auto la = along.make<ConvectionLaw>("convection", ComponentKind::convection);
  ConvectionInput<double> in;
  in.wind = {12, 0, 0};
  in.induced = {-2.5, 0.75, -1.25};
  const Vec3<double> uf = lf->convection_velocity(in), ua = la->convection_velocity(in);
  for (int c = 0; c < 3; ++c) {
    EXPECT_EQ(uf[c], (Vec3<double>{9.5, 0.75, -1.25})[c]);
    EXPECT_EQ(ua[c], (Vec3<double>{9.5, 0, 0})[c]);
  }
  in.wind = {6, 8, 0};  // |u_inf| = 10 along (0.6, 0.8, 0): u_i . e = -1.5 + 0.6 = -0.9
  const Vec3<double> off = la->convection_velocity(in);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(off[c], (10 - 0.9) * in.wind[c] / 10, 1e-14);
  in.wind = {0, 0, 0};
  EXPECT_THROW(la->convection_velocity(in), RunError);
  for (int c = 0; c < 3; ++c) EXPECT_EQ(lf->convection_velocity(in)[c], in.induced[c]);
}

TEST(SmoothedDipole, SmoothingLengthRegularizesTheDipoleAsItsClosedForm) {
  // The plugin template (plugins/template): the dipole with a smoothing
  // length delta, u = 1/(4 pi) [3 r (r.m) - m (r^2 + delta^2)] / (r^2 + delta^2)^(5/2),
  // m = -Gamma w e_n. At the centre -m / (4 pi delta^3); on the axis e_n at
  // distance z, (2 z^2 - delta^2) m / (4 pi (z^2 + delta^2)^(5/2)); delta = 0
  // is the `vortex_dipole` kernel.
  PluginRegistry registry;
  registry.discover(plugin_search_path({test_paths::example_plugins}));
  auto make = [&](const std::string& yaml) {
    ParameterSpec slot("test");
    slot.component("wake", ComponentKind::wake, "", "wake");
    const Parameters p = load_yaml_text(yaml, "test.yaml", slot, registry);
    return registry.create_as<ElementWakeModel>(p.get_component("wake"), ComponentKind::wake, "element wake");
  };
  const double delta = 3.0, gamma = 25, w = 30;
  const auto smooth = make("wake: {type: smoothed_dipole, smoothing_length: 3.0}");
  const auto plain = make("wake: {type: smoothed_dipole}");
  const auto reference = make("wake: vortex_dipole");
  const Vec3<double> n{0, 0.6, 0.8}, c{1, 0, 0}, q0{5, 5, 100};
  const WakeElement<double> e{q0, gamma, n, c, w};
  const Vec3<double> m = n * (-gamma * w);
  const ElementTag tag{5.0, false, AgeUnit::seconds};
  const Vec3<double> centre = smooth->element_velocity(q0, e, tag);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(centre[k], -m[k] / (4 * std::numbers::pi * delta * delta * delta), 1e-12);
  for (double z : {1.0, 3.0, 10.0}) {
    const Vec3<double> u = smooth->element_velocity(q0 + n * z, e, tag);
    const double s2 = z * z + delta * delta;
    const double f = (2 * z * z - delta * delta) / (4 * std::numbers::pi * s2 * s2 * std::sqrt(s2));
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(u[k], f * m[k], 1e-12 * norm(m) / (z * z * z)) << "z = " << z;
  }
  const Vec3<double> q{40, -30, 120};
  const Vec3<double> a = plain->element_velocity(q, e, tag), b = reference->element_velocity(q, e, tag);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(a[k], b[k], 1e-15 * norm(b));
}

// Cores that grow with age (core_growth_viscosity nu_t): an element of age
// tau is the element of a fixed core sqrt(r_0^2 + 4 alpha nu_t tau) (Lamb-
// Oseen's alpha = 1.25643, written here again), in both forms and at points
// inside, at and outside the grown core; a wake without growth ignores the
// age. The independent source is the growth law in closed form.
TEST(VortexWakes, CoresGrowByLambOseensLawWithTheElementsAge) {
  Wakes w;
  const double r0 = 2.0, nu = 3.0, alpha = 1.25643;
  const Vec3<double> n{0, 0, 1}, c{1, 0, 0};
  for (const char* type : {"vortex_loop", "vortex_dipole"})
    for (const double tau : {0.0, 0.4, 3.0, 25.0}) {
      const double grown = std::sqrt(r0 * r0 + 4 * alpha * nu * tau);
      auto growing = w.make(fmt::format("wake: {{type: {}, core_radius: {}, core_growth_viscosity: {}}}", type, r0, nu));
      auto fixed = w.make(fmt::format("wake: {{type: {}, core_radius: {:.17g}}}", type, grown));
      auto plain = w.make(fmt::format("wake: {{type: {}, core_radius: {}}}", type, r0));
      EXPECT_TRUE(growing->reads_element_age());
      EXPECT_FALSE(fixed->reads_element_age());
      WakeElement<double> e{{0, 0, 100}, 40, n, c, 30};
      e.age = tau;
      WakeElement<double> young = e;
      young.age = 0;
      const ElementTag tag{tau, false, AgeUnit::seconds};
      for (const double y : {0.5 * grown, grown, 15.0, 15.0 + grown, 80.0}) {
        const Vec3<double> q{0, y, 100.3};
        const Vec3<double> a = growing->element_velocity(q, e, tag), b = fixed->element_velocity(q, e, tag);
        const double scale = norm(b);
        EXPECT_NEAR(a.x, b.x, 1e-13 * scale) << type << " at age " << tau << ", y " << y;
        EXPECT_NEAR(a.y, b.y, 1e-13 * scale) << type << " at age " << tau << ", y " << y;
        EXPECT_NEAR(a.z, b.z, 1e-13 * scale) << type << " at age " << tau << ", y " << y;
        // Without growth the age is not read.
        EXPECT_EQ(plain->element_velocity(q, e, tag).z, plain->element_velocity(q, young, tag).z);
      }
    }
}
