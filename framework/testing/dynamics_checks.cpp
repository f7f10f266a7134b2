// Conformance checks for kite-dynamics plugins.

#include <set>

#include "checks.hpp"
#include "kitewake/interfaces/kite_dynamics.hpp"

namespace kitewake::testing::detail {

namespace {

constexpr int kWingStateSize = 16;

struct Sizes {
  std::size_t nx, nu, nz, np, nw;
  std::size_t inputs() const { return 2 * nx + nu + nz + np + 3 * nw; }
};

Sizes sizes_of(const DaeLayout& l) {
  return {l.states.size(), l.controls.size(), l.algebraics.size(), l.parameters.size(), l.wings.size()};
}

// Every output of the model as one function of all its inputs.
struct DaeFn {
  const KiteDynamics* model;
  template <class S>
  std::vector<S> operator()(std::span<const S> v) const {
    const DaeLayout& l = model->layout();
    const Sizes s = sizes_of(l);
    std::vector<Vec3<S>> w(s.nw);
    const std::size_t w0 = 2 * s.nx + s.nu + s.nz + s.np;
    for (std::size_t i = 0; i < s.nw; ++i) w[i] = {v[w0 + 3 * i], v[w0 + 3 * i + 1], v[w0 + 3 * i + 2]};
    DaeArguments<S> a;
    a.time = 0.3;
    a.xdot = v.subspan(0, s.nx);
    a.x = v.subspan(s.nx, s.nx);
    a.u = v.subspan(2 * s.nx, s.nu);
    a.z = v.subspan(2 * s.nx + s.nu, s.nz);
    a.theta = v.subspan(2 * s.nx + s.nu + s.nz, s.np);
    a.induced = w;
    std::vector<S> out(l.residuals.size() + l.path_constraints.size() + l.outputs.size() +
                       kWingStateSize * s.nw);
    std::span<S> o(out);
    model->residual(a, o.subspan(0, l.residuals.size()));
    model->path_constraints(a, o.subspan(l.residuals.size(), l.path_constraints.size()));
    model->outputs(a, o.subspan(l.residuals.size() + l.path_constraints.size(), l.outputs.size()));
    std::vector<WingState<S>> ws(s.nw);
    model->wing_states(a, ws);
    std::size_t k = l.residuals.size() + l.path_constraints.size() + l.outputs.size();
    for (const auto& st : ws) {
      for (const auto* p : {&st.position, &st.velocity, &st.apparent_wind, &st.lift_direction, &st.wind})
        for (int c = 0; c < 3; ++c) out[k++] = (*p)[c];
      out[k++] = st.lift_coefficient;
    }
    return out;
  }
};

// A point near the model's nominal values: xdot small, every other input
// within 1 % of its scale from its nominal, induced velocities of 1 m/s.
std::vector<double> sample_inputs(const KiteDynamics& m, std::mt19937_64& g) {
  const DaeLayout& l = m.layout();
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<double> v;
  for (const auto& x : l.states) v.push_back(0.05 * x.scale * u(g));  // xdot
  for (const auto* group : {&l.states, &l.controls, &l.algebraics, &l.parameters})
    for (const auto& x : *group) v.push_back(x.nominal + 0.01 * x.scale * u(g));
  for (std::size_t i = 0; i < 3 * l.wings.size(); ++i) v.push_back(u(g));  // induced velocity, m/s
  return v;
}

void check_variables(const std::vector<VariableInfo>& vars, const char* what, std::set<std::string>& names) {
  for (const auto& v : vars) {
    EXPECT_FALSE(v.name.empty()) << what << ": a variable without a name";
    EXPECT_TRUE(names.insert(v.name).second) << what << ": variable name '" << v.name << "' used twice";
    EXPECT_LE(v.lower, v.upper) << what << " '" << v.name << "': lower bound above upper bound";
    EXPECT_GT(v.scale, 0.0) << what << " '" << v.name << "': scale must be positive";
    EXPECT_TRUE(v.nominal >= v.lower && v.nominal <= v.upper)
        << what << " '" << v.name << "': nominal value outside its bounds";
  }
}

}  // namespace

void register_dynamics_checks(const PluginRegistry& registry, const PluginRecord& record,
                              const std::string& suite) {
  const PluginRecord* r = &record;
  const PluginRegistry* reg = &registry;

  add_test(suite, "layout_is_consistent", [r, reg] {
    auto c = create_example(*reg, *r);
    auto* m = dynamic_cast<const KiteDynamics*>(c.get());
    ASSERT_TRUE(m);
    const DaeLayout& l = m->layout();
    std::set<std::string> names;
    check_variables(l.states, "state", names);
    check_variables(l.controls, "control", names);
    check_variables(l.algebraics, "algebraic", names);
    check_variables(l.parameters, "parameter", names);
    EXPECT_EQ(l.residuals.size(), l.states.size() + l.algebraics.size())
        << "an index-1 DAE has one residual per state and algebraic variable";
    EXPECT_FALSE(l.wings.empty()) << "a kite model has at least one wing";
    // Roles point at variables of the right unit (or are -1: none).
    const auto nx = static_cast<int>(l.states.size()), ny = static_cast<int>(l.outputs.size());
    auto state_role = [&](int index, int width, const char* unit, const std::string& what) {
      if (index < 0) return;
      ASSERT_LE(index + width, nx) << what << ": state index " << index << " out of range";
      for (int k = 0; k < width; ++k) EXPECT_EQ(l.states[index + k].unit, unit) << what << ": " << l.states[index + k].name;
    };
    for (const auto& w : l.wings) {
      EXPECT_GT(w.span, 0.0) << w.name;
      EXPECT_GT(w.aspect_ratio, 0.0) << w.name;
      EXPECT_GT(w.span_efficiency, 0.0) << w.name;
      state_role(w.position_index, 3, "m", w.name + " position");
      state_role(w.lift_coefficient_index, 1, "1", w.name + " C_L");
      state_role(w.roll_index, 1, "rad", w.name + " roll");
      EXPECT_LT(w.airspeed_output, ny) << w.name << ": airspeed output out of range";
    }
    state_role(l.anchor_position_index, 3, "m", "anchor position");
    state_role(l.tether_length_index, 1, "m", "tether length");
    state_role(l.reel_speed_index, 1, "m/s", "reel-out speed");
    EXPECT_EQ(l.tether_length_index < 0, l.reel_speed_index < 0)
        << "a reeling model names both its tether length and its reel-out speed states";
    EXPECT_TRUE(l.output_units.empty() || l.output_units.size() == l.outputs.size())
        << "output_units: one unit per output (" << l.outputs.size() << "), or none";
    EXPECT_LT(l.tether_force_output, ny) << "tether force output out of range";
    if (!l.symmetry.empty()) {
      ASSERT_EQ(l.symmetry.size(), l.states.size()) << "the symmetry maps every state";
      for (std::size_t i = 0; i < l.symmetry.size(); ++i) {
        ASSERT_GE(l.symmetry[i], 0);
        ASSERT_LT(static_cast<std::size_t>(l.symmetry[i]), l.states.size());
        EXPECT_EQ(static_cast<std::size_t>(l.symmetry[l.symmetry[i]]), i) << "the role reversal is an involution";
      }
      ASSERT_EQ(l.control_symmetry.size(), l.controls.size()) << "a role-reversal model maps every control too";
      for (std::size_t i = 0; i < l.control_symmetry.size(); ++i) {
        ASSERT_GE(l.control_symmetry[i], 0);
        ASSERT_LT(static_cast<std::size_t>(l.control_symmetry[i]), l.controls.size());
        EXPECT_EQ(static_cast<std::size_t>(l.control_symmetry[l.control_symmetry[i]]), i)
            << "the controls' role reversal is an involution";
        EXPECT_EQ(l.controls[i].unit, l.controls[l.control_symmetry[i]].unit) << l.controls[i].name;
      }
    }
  });

  // At every parameter set (each enumeration choice, each boolean flipped,
  // the ends of the real ranges, the author's sets).
  add_test(suite, "dae_scalar_types_and_derivatives", [r, reg] {
    for_each_variant(*reg, *r, [&](const Component& c, const ParameterVariant& variant) {
      auto* m = dynamic_cast<const KiteDynamics*>(&c);
      ASSERT_TRUE(m);
      auto g = rng_for("dae");
      for (int k = 0; k < 3; ++k)
        expect_ok(check_derivatives(DaeFn{m}, sample_inputs(*m, g)), variant.label + ", sample " + std::to_string(k));
    });
  });

  // A setting carried as a parameter (VariableInfo::setting: what
  // optimize.sensitivities differentiates the optimum by) must reach the
  // residual: a model that kept using its member value would pass every value
  // and derivative check, with both derivatives zero.
  add_test(suite, "carried_settings_change_the_residual", [r, reg] {
    int carried = 0;
    for_each_variant(*reg, *r, [&](const Component& c, const ParameterVariant& variant) {
      auto* m = dynamic_cast<const KiteDynamics*>(&c);
      ASSERT_TRUE(m);
      const DaeLayout& l = m->layout();
      const Sizes s = sizes_of(l);
      auto g = rng_for("carried");
      const std::vector<double> v = sample_inputs(*m, g);
      const std::size_t theta0 = 2 * s.nx + s.nu + s.nz;
      const DaeFn f{m};
      const auto base = f(std::span<const double>(v));
      for (std::size_t k = 0; k < s.np; ++k) {
        const VariableInfo& p = l.parameters[k];
        if (p.setting.empty()) continue;
        ++carried;
        EXPECT_EQ(p.lower, p.upper) << variant.label << ": carried setting '" << p.name
                                    << "' must be held at its value (lower = upper)";
        std::vector<double> moved = v;
        moved[theta0 + k] += 0.05 * std::max(std::abs(v[theta0 + k]), p.scale);
        const auto after = f(std::span<const double>(moved));
        double change = 0, scale = 0;
        for (std::size_t i = 0; i < l.residuals.size(); ++i)
          change = std::max(change, std::abs(after[i] - base[i])), scale = std::max(scale, std::abs(base[i]));
        EXPECT_GT(change, 1e-9 * std::max(1.0, scale))
            << variant.label << ": the residual does not depend on the carried value of '" << p.name
            << "' (theta[" << k << "]): the model uses its own setting instead";
      }
    });
    if (carried == 0) GTEST_SKIP() << "the model carries no settings";
  });
}

}  // namespace kitewake::testing::detail
