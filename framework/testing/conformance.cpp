#include "kitewake/testing/conformance.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <tuple>

#include "checks.hpp"
#include "kitewake/config/yaml_config.hpp"
#include "kitewake/core/error.hpp"

namespace kitewake::testing {

namespace {
Parameters parameters_with(const ParameterSpec& spec, const PluginRegistry& registry,
                           const std::vector<std::pair<std::string, std::string>>& overrides) {
  return example_parameters_with(spec, registry, overrides, "(conformance parameters)");
}
}  // namespace

Parameters example_parameters(const ParameterSpec& spec, const PluginRegistry& registry) {
  return parameters_with(spec, registry, {});
}

namespace {
std::string exact_text(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

// The authors' sets, handed to register_conformance_tests (the checks run
// after it returns, from the test bodies).
std::vector<ParameterSet>& extra_sets() {
  static std::vector<ParameterSet> sets;
  return sets;
}

// A closed, finite end of a real parameter's range that the default does not
// already sit at: the model's edge case, e.g. zero drag, no wind, a filament
// separation of one span. (Integers are left alone: they are counts and
// iteration limits, where an end such as one iteration is a legitimate
// failure, not an edge of the physics.)
void add_range_ends(const ParamDecl& d, std::vector<detail::ParameterVariant>& v) {
  if (d.type != ParamType::real || !d.default_value) return;
  const double fallback = std::get<double>(*d.default_value);
  for (const auto& [end, open, which] : {std::tuple{d.min, d.min_exclusive, "lower"}, std::tuple{d.max, d.max_exclusive, "upper"}}) {
    if (open || !std::isfinite(end) || end == fallback) continue;
    const std::string text = exact_text(end);
    v.push_back({d.name + " = " + text + " (" + which + " end of its range)", {{d.name, text}}});
  }
}
}  // namespace

namespace detail {

std::vector<ParameterVariant> parameter_variants(const PluginRecord& record) {
  const ParameterSpec& spec = record.descriptor.spec;
  std::vector<ParameterVariant> v{{"default parameters", {}}};
  for (const auto& d : spec.entries()) {
    if (d.type == ParamType::enumeration) {
      for (const auto& choice : d.choices)
        if (!d.default_value || to_string(*d.default_value) != to_string(Value(choice)))
          v.push_back({d.name + " = " + choice, {{d.name, choice}}});
    } else if (d.type == ParamType::boolean && d.default_value) {
      const bool flipped = !std::get<bool>(*d.default_value);
      v.push_back({d.name + " = " + (flipped ? "true" : "false"), {{d.name, flipped ? "true" : "false"}}});
    } else if (record.descriptor.kind != ComponentKind::solver) {
      add_range_ends(d, v);  // solvers: their checks assert optima, which an option's end need not reach
    }
  }
  // Wakes: every element-age parameter (near-wake cut-offs, hybrid's T_A and
  // T_B) at 0.5, 1, 1.5, ... in declaration order, so that the element
  // ages the checks sample fall on both sides of each switch between forms.
  if (record.descriptor.kind == ComponentKind::wake) {
    ParameterVariant staggered{"age parameters at 0.5, 1, ...", {}};
    for (const auto& d : spec.entries())
      if (d.element_age)
        staggered.overrides.push_back({d.name, std::to_string(0.5 * (staggered.overrides.size() + 1))});
    if (!staggered.overrides.empty()) v.push_back(std::move(staggered));
    // Lengths (unit m: core radii, smoothing lengths) at 3 m, so that a core
    // that is off by default (0) is checked, near and inside it (the samples
    // go to fractions and multiples of each length).
    ParameterVariant lengths{"length parameters at 3 m", {}};
    for (const auto& d : spec.entries())
      if (d.type == ParamType::real && d.unit == "m" && d.min <= 3.0 && d.max >= 3.0)
        lengths.overrides.push_back({d.name, "3.0"});
    if (!lengths.overrides.empty()) v.push_back(std::move(lengths));
    // Diffusivities (unit m^2/s: a core's growth by an eddy viscosity) at
    // 1 m^2/s, off (0) by default: the velocity then changes with the
    // element's age, whose derivative the checks take too.
    ParameterVariant diffusivities{"diffusivity parameters at 1 m^2/s", {}};
    for (const auto& d : spec.entries())
      if (d.type == ParamType::real && d.unit == "m^2/s" && d.min <= 1.0 && d.max >= 1.0)
        diffusivities.overrides.push_back({d.name, "1.0"});
    if (!diffusivities.overrides.empty()) v.push_back(std::move(diffusivities));
  }
  for (const auto& set : extra_sets())
    if (set.plugin == record.descriptor.name) v.push_back({set.label, set.values, true});
  return v;
}

std::shared_ptr<Component> create_variant(const PluginRegistry& registry, const PluginRecord& record,
                                          const ParameterVariant& variant) {
  ComponentConfig c;
  c.type = record.descriptor.name;
  c.slot = std::string(to_string(record.descriptor.kind));
  c.parameters = std::make_shared<Parameters>(parameters_with(record.descriptor.spec, registry, variant.overrides));
  return registry.create(c, record.descriptor.kind);
}

void for_each_variant(const PluginRegistry& registry, const PluginRecord& record,
                      const std::function<void(const Component&, const ParameterVariant&)>& check) {
  for (const auto& variant : parameter_variants(record)) {
    std::shared_ptr<Component> c;
    try {
      c = create_variant(registry, record, variant);
    } catch (const std::exception& e) {
      // A combination the kit made up that the plugin rejects (e.g. T_A below
      // T) is not a failure of the plugin; the defaults and the author's own
      // sets must construct.
      if (variant.overrides.empty() || variant.authors) {
        ADD_FAILURE() << record.descriptor.name << " at " << variant.label << ": " << e.what();
        continue;
      }
      std::printf("[ note ] %s: not checked at %s: %s\n", record.descriptor.name.c_str(), variant.label.c_str(), e.what());
      continue;
    }
    SCOPED_TRACE(variant.label);
    check(*c, variant);
  }
}

namespace {
// What one check may print of derivative disagreements: the first few, then
// a count (a wrong derivative repeats at every sample and parameter set).
constexpr std::size_t kFailuresShownPerCheck = 5;
struct FailureBudget {
  std::size_t shown = 0, withheld = 0;
};
thread_local FailureBudget budget;

class FunctionTest : public ::testing::Test {
 public:
  explicit FunctionTest(std::function<void()> body) : body_(std::move(body)) {}
  void TestBody() override {
    budget = {};
    body_();
    if (budget.withheld > 0)
      ADD_FAILURE() << "... and " << budget.withheld << " more disagreements of this check not shown";
  }

 private:
  std::function<void()> body_;
};
}  // namespace

void add_test(const std::string& suite, const std::string& name, std::function<void()> body) {
  ::testing::RegisterTest(suite.c_str(), name.c_str(), nullptr, nullptr, __FILE__, __LINE__,
                          [body]() -> ::testing::Test* { return new FunctionTest(body); });
}

std::shared_ptr<Component> create_example(const PluginRegistry& registry, const PluginRecord& record) {
  return create_variant(registry, record, {});
}

void expect_ok(const DerivativeReport& report, const std::string& where) {
  for (const auto& f : report.failures) {
    if (budget.shown < kFailuresShownPerCheck) ADD_FAILURE() << where << ": " << f, ++budget.shown;
    else ++budget.withheld;
  }
  budget.withheld += report.more_failures;
  // One note per distinct reason, not per sample.
  static thread_local std::string last_note;
  for (const auto& n : report.notes)
    if (n != last_note) std::printf("[ note ] %s: %s\n", where.c_str(), n.c_str()), last_note = n;
}

std::mt19937_64 rng_for(const std::string& check) {
  // FNV-1a of the check's name: fixed across compilers and runs.
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char ch : check) h = (h ^ ch) * 1099511628211ull;
  return std::mt19937_64(h);
}

}  // namespace detail

std::vector<std::string> parameter_set_labels(const PluginRecord& record) {
  std::vector<std::string> labels;
  for (const auto& v : detail::parameter_variants(record)) labels.push_back(v.label);
  return labels;
}

void register_conformance_tests(const PluginRegistry& registry, const std::vector<std::string>& only,
                                const std::vector<ParameterSet>& extra) {
  using namespace detail;
  for (const auto& set : extra) {
    if (!registry.find(set.plugin))
      throw InputError("conformance parameter set '" + set.label + "': no plugin named '" + set.plugin + "'");
    extra_sets().push_back(set);
  }
  for (const auto& rec : registry.records()) {
    const auto& d = rec.descriptor;
    if (!only.empty() && std::find(only.begin(), only.end(), d.name) == only.end()) continue;
    const std::string suite = std::string(to_string(d.kind)) + "/" + d.name;
    const PluginRecord* r = &rec;
    const PluginRegistry* reg = &registry;
    add_test(suite, "spec_is_well_formed", [r] {
      for (const auto& p : r->descriptor.spec.problems()) ADD_FAILURE() << p;
      EXPECT_FALSE(r->descriptor.summary.empty()) << "the plugin has no summary";
      EXPECT_FALSE(r->descriptor.version.empty()) << "the plugin has no version";
    });
    add_test(suite, "constructs_from_defaults", [r, reg] {
      std::shared_ptr<Component> c;
      ASSERT_NO_THROW(c = create_example(*reg, *r));
      ASSERT_TRUE(c);
      EXPECT_EQ(c->kind(), r->descriptor.kind);
      EXPECT_EQ(c->identity().name, r->descriptor.name);
    });
    switch (d.kind) {
      case ComponentKind::wake: register_wake_checks(registry, rec, suite); break;
      case ComponentKind::convection: register_convection_checks(registry, rec, suite); break;
      case ComponentKind::dynamics: register_dynamics_checks(registry, rec, suite); break;
      case ComponentKind::solver: register_solver_checks(registry, rec, suite); break;
    }
  }
}

}  // namespace kitewake::testing
