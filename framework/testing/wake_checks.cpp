// Conformance checks for wake plugins (both faces of kitewake/interfaces/wake_model.hpp).

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <optional>
#include <set>

#include "checks.hpp"
#include "kitewake/interfaces/wake_model.hpp"

namespace kitewake::testing::detail {

namespace {

Vec3<double> random_unit(std::mt19937_64& g) {
  std::normal_distribution<double> n(0.0, 1.0);
  Vec3<double> v{n(g), n(g), n(g)};
  return v / norm(v);
}

// One element and a field point. Samples cycle through three places, since
// kernels differ from their far field near the element: a few widths away
// (where every kernel is smooth), near the element's centre and near one of
// its trailing filaments (the lines through the tips at -+w/2 along e_n x
// e_c, along e_c), at distances from `near` (the plugin's length
// parameters, e.g. a core radius, and fractions of the width) so that a core
// or smoothing is sampled inside, at its edge and outside. The element's age
// in seconds (WakeElement::age) is the tag's, on a 5 s period for an age in
// periods.
constexpr double kSamplePeriod = 5.0;
std::vector<double> element_sample(std::mt19937_64& g, int k, const std::vector<double>& near, const ElementTag& tag) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Vec3<double> pos{50 * u(g), 50 * u(g), 100 + 50 * u(g)};
  const Vec3<double> n = random_unit(g);
  Vec3<double> c = cross(n, random_unit(g));
  c = c / norm(c);
  const double gamma = 20 + 15 * u(g), width = 20 + 10 * u(g);
  std::vector<double> d{0.1 * width, 0.3 * width};
  d.insert(d.end(), near.begin(), near.end());
  const double dist = d[static_cast<std::size_t>(k / 3) % d.size()] * (1 + 0.2 * u(g));
  Vec3<double> at;
  switch (k % 3) {
    case 0: at = pos + random_unit(g) * (width * (3.5 + 1.5 * u(g))); break;
    case 1: at = pos + random_unit(g) * dist; break;
    default: {
      // Off a trailing filament: perpendicular to it (along e_c) at `dist`,
      // somewhere along its length near the element.
      const Vec3<double> eb = cross(n, c);
      Vec3<double> side = cross(c, random_unit(g));
      side = side / norm(side);
      at = pos + eb * (0.5 * width * (u(g) < 0 ? -1.0 : 1.0)) + c * (0.5 * width * u(g)) + side * dist;
    }
  }
  const double age = tag.unit == AgeUnit::seconds ? tag.age : kSamplePeriod * tag.age;
  return {at.x, at.y, at.z, pos.x, pos.y, pos.z, gamma, n.x, n.y, n.z, c.x, c.y, c.z, width, age};
}

// The positive lengths (unit m) among a plugin's parameters at a variant:
// core radii, smoothing lengths.
std::vector<double> length_scales(const PluginRecord& record, const ParameterVariant& v) {
  std::vector<double> out;
  for (const auto& d : record.descriptor.spec.entries()) {
    if (d.type != ParamType::real || d.unit != "m") continue;
    double value = d.default_value ? std::get<double>(*d.default_value) : 0.0;
    for (const auto& [key, text] : v.overrides)
      if (key == d.name) value = std::atof(text.c_str());
    if (value > 0 && std::isfinite(value)) out.insert(out.end(), {0.5 * value, value, 2.0 * value});
  }
  return out;
}

// The input of a failed sample, for the message.
std::string input_text(const std::vector<double>& x) {
  std::string t = "input (";
  for (std::size_t i = 0; i < x.size(); ++i) t += (i ? ", " : "") + detail::num(x[i]);
  return t + ")";
}

// x = (at, element, its age in s) or (at, element, age, the carried
// settings' values).
constexpr std::size_t kAgeInput = 14, kCarriedInputs = 15;
struct ElementVelocity {
  const ElementWakeModel* model;
  ElementTag tag;
  template <class S>
  std::vector<S> operator()(std::span<const S> x) const {
    const Vec3<S> at{x[0], x[1], x[2]};
    const WakeElement<S> e{{x[3], x[4], x[5]}, x[6], {x[7], x[8], x[9]}, {x[10], x[11], x[12]}, x[13], x[kAgeInput]};
    const Vec3<S> u = x.size() > kCarriedInputs ? model->element_velocity(at, e, tag, x.subspan(kCarriedInputs))
                                                : model->element_velocity(at, e, tag);
    return {u.x, u.y, u.z};
  }
};

// A real setting's value at a variant (its default, or the variant's override).
std::optional<double> setting_value(const PluginRecord& record, const ParameterVariant& v, const std::string& name,
                                    std::string* unit) {
  for (const auto& d : record.descriptor.spec.entries()) {
    if (d.name != name || d.type != ParamType::real) continue;
    *unit = d.unit;
    double value = d.default_value ? std::get<double>(*d.default_value) : 0.0;
    for (const auto& [key, text] : v.overrides)
      if (key == d.name) value = std::atof(text.c_str());
    return value;
  }
  return std::nullopt;
}

struct Shedding {
  const ElementWakeModel* model;
  template <class S>
  std::vector<S> operator()(std::span<const S> x) const {
    SheddingInput<S> in;
    in.wing_position = {x[0], x[1], x[2]};
    in.apparent_wind = {x[3], x[4], x[5]};
    in.lift_direction = {x[6], x[7], x[8]};
    in.lift_coefficient = x[9];
    in.span = 40;
    in.aspect_ratio = 10;
    in.span_efficiency = 0.8;
    const WakeElement<S> e = model->shed(in);
    return {e.position.x, e.position.y, e.position.z, e.circulation, e.normal.x, e.normal.y,
            e.normal.z, e.chord.x, e.chord.y, e.chord.z, e.width};
  }
};

// x = (C_L, kappa_0) at paper T's equilibrium, or (C_L, kappa_0, lambda) at
// an orbit's own wing speed ratio.
struct SteadyFn {
  const SteadyWakeModel* model;
  double parasitic_drag = 0.01;
  template <class S>
  std::vector<S> operator()(std::span<const S> x) const {
    SteadyOperatingPoint<S> op;
    op.lift_coefficient = x[0];
    op.inverse_turning_ratio = x[1];
    op.aspect_ratio = 10;
    op.parasitic_drag = parasitic_drag;
    if (x.size() > 2) op.wing_speed_ratio = x[2];
    const auto r = model->steady_induction(op);
    return {r.axial_induction, r.radial_induction, r.glide_ratio, r.torsional_parameter, r.near_axial_induction};
  }
};

// Ages on both sides of the staggered age parameters (0.5, 1, 1.5) of
// parameter_variants, and far beyond; own and other wake; on both clocks
// (seconds as in simulate, periods as in optimize), alternating.
const std::vector<ElementTag>& sample_tags() {
  constexpr auto s = AgeUnit::seconds, T = AgeUnit::periods;
  static const std::vector<ElementTag> tags{{0.05, true, s},  {0.05, false, T}, {0.75, true, T},
                                            {0.75, false, s}, {1.25, true, s},  {1.25, false, T},
                                            {20.0, true, T},  {20.0, false, s}, {1e3, false, s},
                                            {1e3, false, T}};
  return tags;
}

std::string tag_text(const ElementTag& t) {
  return std::string(t.own_wake ? "own" : "other") + " wake, age " + std::to_string(t.age) + " " +
         std::string(to_string(t.unit));
}

const char* form_name(ElementForm f) {
  switch (f) {
    case ElementForm::ignored: return "ignored";
    case ElementForm::loop: return "loop";
    case ElementForm::dipole: return "dipole";
  }
  return "?";
}

}  // namespace

void register_wake_checks(const PluginRegistry& registry, const PluginRecord& record,
                          const std::string& suite) {
  const PluginRecord* r = &record;
  const PluginRegistry* reg = &registry;
  const std::string name = record.descriptor.name;
  // Only the checks of the model's face apply; a model that cannot be built
  // from its defaults fails `constructs_from_defaults` and gets no more.
  std::optional<WakeFace> face;
  try {
    auto probe = create_example(registry, record);
    if (auto* w = dynamic_cast<const WakeModel*>(probe.get())) face = w->face();
  } catch (const std::exception&) {
  }
  if (!face) return;
  if (*face == WakeFace::steady) {
    add_test(suite, "steady_induction_scalar_types_and_derivatives", [r, reg, name] {
      for_each_variant(*reg, *r, [&](const Component& c, const ParameterVariant& v) {
        const std::string& variant = v.label;
        auto* m = dynamic_cast<const SteadyWakeModel*>(&c);
        ASSERT_TRUE(m);
        auto g = rng_for("steady");
        std::uniform_real_distribution<double> u(0.0, 1.0);
        for (int k = 0; k < 6; ++k) {
          const std::vector<double> x{0.5 + u(g), 0.05 + 0.25 * u(g)};
          expect_ok(check_derivatives(SteadyFn{m}, x), variant + ", operating point " + std::to_string(k));
          const std::vector<double> xl{x[0], x[1], 2.0 + 4.0 * u(g)};
          expect_ok(check_derivatives(SteadyFn{m}, xl),
                    variant + ", operating point " + std::to_string(k) + " at lambda " + std::to_string(xl[2]));
        }
      });
    });
    // The equilibrium is one orbit among others: given its own wing speed
    // ratio (lambda = G), a model must predict the equilibrium's induction.
    // At moderate loading (C_D0 = 0.2, G about 4, a_z about 0.15): for a given
    // lambda paper T's closure also has a highly loaded root (a_z near 1, the
    // wake nearly at rest), which a model at a given lambda does not take
    // (it continues the straight wake, lambda_0 = lambda / (1 - lambda C_L /
    // (pi AR))), while the equilibrium iteration reaches it when C_D0 is small.
    add_test(suite, "steady_induction_at_the_equilibrium_speed_ratio_is_the_equilibrium", [r, reg, name] {
      for_each_variant(*reg, *r, [&](const Component& c, const ParameterVariant& v) {
        auto* m = dynamic_cast<const SteadyWakeModel*>(&c);
        ASSERT_TRUE(m);
        auto g = rng_for("steady_equilibrium");
        std::uniform_real_distribution<double> u(0.0, 1.0);
        for (int k = 0; k < 6; ++k) {
          const std::vector<double> x{0.5 + u(g), 0.05 + 0.25 * u(g)};
          const SteadyFn f{m, 0.2};
          const auto eq = f(std::span<const double>(x));
          const std::vector<double> xl{x[0], x[1], eq[2]};
          const auto at = f(std::span<const double>(xl));
          const char* names[5] = {"axial_induction", "radial_induction", "glide_ratio", "torsional_parameter",
                                  "near_axial_induction"};
          for (int i = 0; i < 5; ++i)
            EXPECT_NEAR(at[i], eq[i], 1e-9 * std::max(1.0, std::abs(eq[i])))
                << v.label << ": " << names[i] << " at C_L " << x[0] << ", kappa_0 " << x[1] << ", lambda = G = "
                << eq[2];
          // ... and it must take the orbit's lambda: away from G the wake
          // moves at another speed, so the axial induction differs (a model
          // that ignores lambda and returns the equilibrium passes the check
          // above).
          for (const double f : {0.8, 1.25}) {
            const std::vector<double> xo{x[0], x[1], f * eq[2]};
            const auto off = SteadyFn{m, 0.2}(std::span<const double>(xo));
            EXPECT_GT(std::abs(off[0] - eq[0]), 1e-6 * std::abs(eq[0]))
                << v.label << ": axial_induction at lambda = " << f << " G equals the equilibrium's (" << eq[0]
                << ") at C_L " << x[0] << ", kappa_0 " << x[1] << ": the model ignores the orbit's wing speed ratio";
          }
        }
      });
    });
    return;
  }

  add_test(suite, "element_velocity_scalar_types_and_derivatives", [r, reg, name] {
    std::set<ElementForm> forms;
    for_each_variant(*reg, *r, [&](const Component& c, const ParameterVariant& v) {
        const std::string& variant = v.label;
      auto* m = dynamic_cast<const ElementWakeModel*>(&c);
      ASSERT_TRUE(m);
      auto g = rng_for("element_velocity");
      const auto near = length_scales(*r, v);
      for (const auto& tag : sample_tags()) {
        const ElementForm form = m->element_form(tag);
        if (form == ElementForm::ignored) continue;
        forms.insert(form);
        for (int k = 0; k < 9; ++k) {
          const auto x = element_sample(g, k, near, tag);
          expect_ok(check_derivatives(ElementVelocity{m, tag}, x), variant + ", " + tag_text(tag) + " (" +
                                                                      form_name(form) + "), sample " +
                                                                      std::to_string(k) + ", " + input_text(x));
        }
      }
    });
    EXPECT_FALSE(forms.empty()) << "the model ignores elements of every age and origin";
    std::string text;
    for (ElementForm f : forms) text += std::string(text.empty() ? "" : ", ") + form_name(f);
    std::printf("[ note ] %s: element forms checked: %s\n", name.c_str(), text.c_str());
  });

  // A carried setting (what optimize.sensitivities can name as wake.NAME) is
  // one of the model's real settings, with its unit and value; given its own
  // value the velocity is the plain one, exactly; and its derivative by the
  // setting is right (against central differences, like the others).
  add_test(suite, "carried_settings_are_its_settings_and_differentiate", [r, reg] {
    int carried = 0;
    for_each_variant(*reg, *r, [&](const Component& c, const ParameterVariant& v) {
      auto* m = dynamic_cast<const ElementWakeModel*>(&c);
      ASSERT_TRUE(m);
      const auto settings = m->carried_settings();
      std::vector<double> own;
      for (const auto& cs : settings) {
        std::string unit;
        const auto value = setting_value(*r, v, cs.name, &unit);
        ASSERT_TRUE(value) << v.label << ": carried setting '" << cs.name << "' is not a real setting of the model";
        EXPECT_EQ(cs.unit, unit) << v.label << ": carried setting '" << cs.name << "'";
        EXPECT_EQ(cs.value, *value) << v.label << ": carried setting '" << cs.name << "' is not the model's value";
        own.push_back(cs.value);
      }
      if (settings.empty()) return;
      ++carried;
      std::vector<int> moved(settings.size(), 0);
      auto g = rng_for("carried");
      const auto near = length_scales(*r, v);
      for (const auto& tag : sample_tags()) {
        if (m->element_form(tag) == ElementForm::ignored) continue;
        for (int k = 0; k < 6; ++k) {
          auto x = element_sample(g, k, near, tag);
          const auto plain = ElementVelocity{m, tag}.operator()<double>(std::span<const double>(x));
          x.insert(x.end(), own.begin(), own.end());
          const auto with = ElementVelocity{m, tag}.operator()<double>(std::span<const double>(x));
          EXPECT_EQ(with, plain) << v.label << ", " << tag_text(tag) << ": with its own carried values";
          expect_ok(check_derivatives(ElementVelocity{m, tag}, x),
                    v.label + ", " + tag_text(tag) + " with carried settings, sample " + std::to_string(k) + ", " +
                        input_text(x));
          // The velocity must depend on each carried value (a model that
          // keeps using its own value has a zero derivative that the
          // differences cannot tell from right).
          for (std::size_t i = 0; i < own.size(); ++i) {
            auto y = x;
            y[kCarriedInputs + i] = 1.5 * own[i] + 0.1 * x[13];  // x[13]: the element's width
            if (ElementVelocity{m, tag}.operator()<double>(std::span<const double>(y)) != with) ++moved[i];
          }
        }
      }
      for (std::size_t i = 0; i < own.size(); ++i)
        EXPECT_GT(moved[i], 0) << v.label << ": the element velocity does not depend on the carried value of '"
                               << settings[i].name << "' (the model uses its own value instead)";
    });
    if (carried == 0) GTEST_SKIP() << "the model carries no settings";
  });

  // WakeElement::age (seconds, carrying T's derivative in optimize) may be
  // read only by a model that says so: optimize passes T into the induced
  // velocity rows only then, so an undeclared reader's derivative by T would
  // be missing from the NLP (every value and derivative check here passes).
  // A model that declares it must change with the age somewhere.
  add_test(suite, "element_age_is_read_only_when_declared", [r, reg] {
    for_each_variant(*reg, *r, [&](const Component& c, const ParameterVariant& v) {
      auto* m = dynamic_cast<const ElementWakeModel*>(&c);
      ASSERT_TRUE(m);
      auto g = rng_for("element_age");
      const auto near = length_scales(*r, v);
      int moved = 0, sampled = 0;
      for (const auto& tag : sample_tags()) {
        if (m->element_form(tag) == ElementForm::ignored) continue;
        for (int k = 0; k < 6; ++k) {
          auto x = element_sample(g, k, near, tag);
          const auto u = ElementVelocity{m, tag}.operator()<double>(std::span<const double>(x));
          x[kAgeInput] = 3.0 * x[kAgeInput] + 7.0;
          const auto older = ElementVelocity{m, tag}.operator()<double>(std::span<const double>(x));
          ++sampled;
          if (older != u) ++moved;
        }
      }
      if (!m->reads_element_age())
        EXPECT_EQ(moved, 0) << v.label << ": the element velocity changes with WakeElement::age in " << moved
                            << " of " << sampled
                            << " samples, but reads_element_age() is false: optimize would drop its derivative by T";
      else
        EXPECT_GT(moved, 0) << v.label << ": reads_element_age() is true but no sampled velocity changes with the age";
    });
  });

  // An element's form may depend on its age only through thresholds
  // declared with ParameterSpec::age: those are read on the consumer's clock
  // (seconds in simulate, periods T in optimize). A real parameter in
  // seconds that moves a form boundary is such a threshold declared with
  // s.real(..., "s"): optimize would compare ages in periods against it as
  // if they were seconds, and the replay would not convert it.
  auto seconds_not_age = [](const ParamDecl& d) {
    return d.type == ParamType::real && d.unit == "s" && !d.element_age && d.default_value;
  };
  const auto& entries = record.descriptor.spec.entries();
  if (std::any_of(entries.begin(), entries.end(), seconds_not_age))
  add_test(suite, "age_thresholds_are_declared_as_ages", [r, reg, seconds_not_age] {
    for (const auto& d : r->descriptor.spec.entries()) {
      if (!seconds_not_age(d)) continue;
      const double base = std::get<double>(*d.default_value);
      std::vector<double> values;
      for (const double v : {0.3, 0.7, 1.3, 3.0})
        if (v >= d.min && v <= d.max && v != base) values.push_back(v);
      std::vector<std::shared_ptr<Component>> models;
      for (const double v : values) {
        try {
          models.push_back(create_variant(*reg, *r, {d.name + " = " + std::to_string(v), {{d.name, std::to_string(v)}}}));
        } catch (const std::exception&) {
        }
      }
      for (std::size_t a = 0; a + 1 < models.size(); ++a) {
        auto* m1 = dynamic_cast<const ElementWakeModel*>(models[a].get());
        auto* m2 = dynamic_cast<const ElementWakeModel*>(models[a + 1].get());
        ASSERT_TRUE(m1 && m2);
        for (const AgeUnit unit : {AgeUnit::seconds, AgeUnit::periods})
          for (const bool own : {true, false})
            for (double age = 0.01; age < 100; age *= 1.1) {
              const ElementTag tag{age, own, unit};
              if (m1->element_form(tag) == m2->element_form(tag)) continue;
              ADD_FAILURE() << "'" << d.name << "' (a real in s) moves the element forms: " << tag_text(tag)
                            << " is " << form_name(m1->element_form(tag)) << " at " << values[a] << " s and "
                            << form_name(m2->element_form(tag)) << " at " << values[a + 1]
                            << " s. An age threshold must be declared with ParameterSpec::age, so that optimize "
                               "reads it in periods T";
              return;  // one message is enough
            }
      }
    }
  });

  add_test(suite, "ignored_elements_induce_nothing", [r, reg] {
    int evaluated = 0;
    for_each_variant(*reg, *r, [&](const Component& c, const ParameterVariant& v) {
        const std::string& variant = v.label;
      auto* m = dynamic_cast<const ElementWakeModel*>(&c);
      ASSERT_TRUE(m);
      auto g = rng_for("ignored");
      const auto near = length_scales(*r, v);
      for (const auto& tag : sample_tags()) {
        if (m->element_form(tag) != ElementForm::ignored) continue;
        for (int k = 0; k < 3; ++k) {
          const auto x = element_sample(g, k, near, tag);
          const auto u = ElementVelocity{m, tag}.operator()<double>(std::span<const double>(x));
          EXPECT_EQ(u, (std::vector<double>{0, 0, 0})) << variant << ", " << tag_text(tag);
          // ... and in the AD types: an ignored element has no derivatives either.
          const auto report = check_derivatives(ElementVelocity{m, tag}, x);
          expect_ok(report, variant + ", ignored " + tag_text(tag));
          ++evaluated;
        }
      }
    });
    if (evaluated == 0) GTEST_SKIP() << "the model ignores no element at any sampled parameter set and age";
  });

  add_test(suite, "shedding_scalar_types_and_derivatives", [r, reg, name] {
    for_each_variant(*reg, *r, [&](const Component& c, const ParameterVariant& v) {
        const std::string& variant = v.label;
      auto* m = dynamic_cast<const ElementWakeModel*>(&c);
      ASSERT_TRUE(m);
      auto g = rng_for("shedding");
      std::uniform_real_distribution<double> u(-1.0, 1.0);
      for (int k = 0; k < 6; ++k) {
        const Vec3<double> ua{60 + 20 * u(g), 10 * u(g), 10 * u(g)};
        Vec3<double> lift = cross(ua, random_unit(g));
        lift = lift / norm(lift) * (1 + 0.3 * u(g));
        const std::vector<double> x{100 * u(g), 100 * u(g), 200 + 50 * u(g), ua.x, ua.y, ua.z,
                                    lift.x,     lift.y,     lift.z,         1 + 0.5 * u(g)};
        const auto e = Shedding{m}.operator()<double>(std::span<const double>(x));
        // Paper B Eq. 22: a unit normal and a unit chord, orthogonal.
        const Vec3<double> n{e[4], e[5], e[6]}, ch{e[7], e[8], e[9]};
        EXPECT_NEAR(norm(n), 1.0, 1e-12) << variant;
        EXPECT_NEAR(norm(ch), 1.0, 1e-12) << variant;
        EXPECT_NEAR(dot(n, ch), 0.0, 1e-12) << variant;
        expect_ok(check_derivatives(Shedding{m}, x), variant + ", shedding sample " + std::to_string(k));
      }
    });
  });
}

}  // namespace kitewake::testing::detail

namespace kitewake::testing {

std::set<ElementForm> element_forms_sampled(const PluginRegistry& registry, const PluginRecord& record) {
  std::set<ElementForm> forms;
  for (const auto& variant : detail::parameter_variants(record)) {
    try {
      const auto c = detail::create_variant(registry, record, variant);
      if (auto* m = dynamic_cast<const ElementWakeModel*>(c.get()))
        for (const auto& tag : detail::sample_tags()) forms.insert(m->element_form(tag));
    } catch (const std::exception&) {
    }
  }
  return forms;
}

}  // namespace kitewake::testing

