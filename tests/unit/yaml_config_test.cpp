// Strict YAML loading: every error with file, line, column and reason, all
// errors of a file together.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "kitewake/config/yaml_config.hpp"
#include "kitewake/core/error.hpp"
#include "kitewake/plugin/registry.hpp"
#include "test_paths.hpp"

using ::testing::HasSubstr;
using namespace kitewake;

namespace {

ParameterSpec test_spec() {
  ParameterSpec s("test");
  s.real("span", 44.7, "m", "Wing span b.").above(0);
  s.integer("intervals", 8, "Collocation intervals.").at_least(1);
  s.boolean("periodic", true, "Periodic orbit.");
  s.enumeration("scheme", {"radau", "legendre"}, "radau", "Collocation scheme.");
  s.real_vector("wind", {12, 0, 0}, "m/s", "Wind vector.").of_size(3);
  s.required_real("tether_length", "m", "Main tether length.", 600).above(0);
  s.component("convection", ComponentKind::convection, "free", "Convection law.");
  s.options("solver_options", "Pass-through options.");
  ParameterSpec sub("a section");
  sub.real("tolerance", 1e-6, "1", "Quadrature tolerance.").above(0);
  s.section("probe", sub, "Probe settings.");
  return s;
}

struct Loaded {
  PluginRegistry registry;
  Loaded() { registry.discover(plugin_search_path({test_paths::example_plugins})); }
  Parameters load(const std::string& text) { return load_yaml_text(text, "case.yaml", test_spec(), registry); }
  std::string error(const std::string& text) {
    try {
      load(text);
    } catch (const InputError& e) {
      return e.what();
    }
    return "(no error)";
  }
};

}  // namespace

TEST(YamlConfig, DefaultsAndGivenValues) {
  Loaded l;
  const Parameters p = l.load("tether_length: 700\nspan: .inf\nwind: [10, 1, 0]\nscheme: legendre\n");
  EXPECT_EQ(p.get_real("tether_length"), 700);
  EXPECT_TRUE(std::isinf(p.get_real("span")));
  EXPECT_EQ(p.get_int("intervals"), 8);
  EXPECT_EQ(p.get_real_vector("wind"), (std::vector<double>{10, 1, 0}));
  EXPECT_EQ(p.get_string("scheme"), "legendre");
  EXPECT_TRUE(p.given("span"));
  EXPECT_FALSE(p.given("intervals"));
  EXPECT_EQ(p.location("wind").line, 3);
  // The default component gets its plugin's defaults.
  EXPECT_EQ(p.get_component("convection").type, "free");
  EXPECT_EQ(p.get_component("probe").parameters, nullptr);  // an absent section stays absent
  const Parameters q = l.load("tether_length: 1\nprobe: {}\n");
  EXPECT_EQ(q.get_component("probe").parameters->get_real("tolerance"), 1e-6);
}

TEST(YamlConfig, UnknownKeyNamesFileLineColumnAndNearestKey) {
  Loaded l;
  EXPECT_EQ(l.error("tether_length: 1\n  \nspna: 3\n"),
            "case.yaml:3:1: unknown key 'spna'; did you mean 'span'?");
}

TEST(YamlConfig, AllErrorsOfAFileReportedTogetherOneLineEach) {
  Loaded l;
  const std::string e = l.error(
      "span: -1\nintervals: 2.5\nperiodic: maybe\nscheme: radua\nwind: [1, 2]\nwidth: 3\n");
  EXPECT_THAT(e, HasSubstr("case.yaml:1:7: span: -1 is out of range (0, inf)"));
  EXPECT_THAT(e, HasSubstr("case.yaml:2:12: intervals: expected an integer, got '2.5'"));
  EXPECT_THAT(e, HasSubstr("case.yaml:3:11: periodic: expected true or false, got 'maybe'"));
  EXPECT_THAT(e, HasSubstr("scheme: 'radua' is not one of: radau, legendre; did you mean 'radau'?"));
  EXPECT_THAT(e, HasSubstr("case.yaml:5:7: wind: expected 3 values, got 2"));
  EXPECT_THAT(e, HasSubstr("case.yaml:6:1: unknown key 'width'"));
  EXPECT_THAT(e, HasSubstr("missing required key 'tether_length' (real, m: Main tether length.)"));
  EXPECT_EQ(std::count(e.begin(), e.end(), '\n'), 6) << e;  // 7 errors, 7 lines
}

// A quoted value or key holding a newline or another control character (the
// Python fuzz target's finding: a dict's string value): escaped, so that
// each problem stays one line that starts with its place.
TEST(YamlConfig, AQuotedNewlineStaysInsideItsProblemsOneLine) {
  Loaded l;
  const std::string e = l.error("tether_length: 1\nspan: \"3\\n\\tm\"\n\"wi\\x01dth\": 3\n");
  EXPECT_THAT(e, HasSubstr("case.yaml:2:7: span: expected a real number, got '3\\n\\tm'"));
  EXPECT_THAT(e, HasSubstr("case.yaml:3:1: unknown key 'wi\\x01dth'"));
  EXPECT_EQ(std::count(e.begin(), e.end(), '\n'), 1) << e;  // 2 errors, 2 lines
}

TEST(YamlConfig, NestedComponentValidatedAgainstThePluginsOwnSpec) {
  Loaded l;
  const Parameters p = l.load("tether_length: 1\nconvection: {type: near, direction: x}\n");
  const auto& c = p.get_component("convection");
  EXPECT_EQ(c.type, "near");
  EXPECT_EQ(c.parameters->get_string("direction"), "x");
  EXPECT_EQ(l.error("tether_length: 1\nconvection:\n  type: near\n  directoin: x\n"),
            "case.yaml:4:3: convection: unknown key 'directoin'; did you mean 'direction'?");
  // The shorthand `slot: name`.
  EXPECT_EQ(l.load("tether_length: 1\nconvection: far\n").get_component("convection").type, "far");
}

TEST(YamlConfig, UnknownPluginTypeSuggestsTheNearest) {
  Loaded l;
  EXPECT_EQ(l.error("tether_length: 1\nconvection: {type: nera}\n"),
            "case.yaml:2:20: convection: no convection plugin named 'nera'; did you mean 'near'?");
}

TEST(YamlConfig, PluginOfTheWrongKindForTheSlot) {
  Loaded l;
  EXPECT_THAT(l.error("tether_length: 1\nconvection: {type: smoothed_dipole}\n"),
              HasSubstr("case.yaml:2:20: convection: 'smoothed_dipole' is a wake plugin ("));
  EXPECT_THAT(l.error("tether_length: 1\nconvection: {type: smoothed_dipole}\n"),
              HasSubstr("), but this slot needs a convection plugin"));
}

TEST(YamlConfig, DuplicateKeysAreErrors) {
  Loaded l;
  EXPECT_EQ(l.error("tether_length: 1\nspan: 3\nspan: 4\n"), "case.yaml:3:1: duplicate key 'span'");
}

TEST(YamlConfig, SyntaxErrorHasAPosition) {
  Loaded l;
  EXPECT_THAT(l.error("tether_length: [1, 2\n"), HasSubstr("case.yaml:2:1: YAML syntax error"));
}

TEST(YamlConfig, OptionsKeepTypesAndOrder) {
  Loaded l;
  const Parameters p = l.load("tether_length: 1\nsolver_options: {mu_init: 0.01, max_iter: 5, warm: yes}\n");
  const auto& o = p.get_options("solver_options");
  ASSERT_EQ(o.size(), 3u);
  EXPECT_EQ(o[0].first, "mu_init");
  EXPECT_EQ(std::get<double>(o[0].second), 0.01);
  EXPECT_EQ(std::get<std::int64_t>(o[1].second), 5);
  EXPECT_EQ(std::get<std::string>(o[2].second), "yes");
}

TEST(YamlConfig, NaNIsNeverAccepted) {
  Loaded l;
  EXPECT_THAT(l.error("tether_length: .nan\n"), HasSubstr("tether_length: expected a real number, got '.nan'"));
}

TEST(YamlConfig, SectionKeysAreStrictToo) {
  Loaded l;
  EXPECT_EQ(l.error("tether_length: 1\nprobe:\n  tolerence: 1e-3\n"),
            "case.yaml:3:3: probe: unknown key 'tolerence'; did you mean 'tolerance'?");
}

// `mode:` selects the keys that apply, as `type:` selects a plugin's: a key of
// another mode is an error at its own line, a key of the mode is accepted.
TEST(YamlConfig, AKeyOfAnotherModeIsAnErrorAtItsLine) {
  ParameterSpec s("modes");
  s.enumeration("mode", {"orbit", "marching"}, "orbit", "Mode.");
  s.real("duration", 0, "s", "Simulated time.").only_when("mode", {"marching"});
  s.integer("samples", 64, "Samples.").only_when("mode", {"orbit"});
  EXPECT_TRUE(s.problems().empty());
  PluginRegistry registry;
  EXPECT_NO_THROW(load_yaml_text("mode: marching\nduration: 3\n", "case.yaml", s, registry));
  try {
    load_yaml_text("mode: marching\nduration: 3\nsamples: 8\n", "case.yaml", s, registry);
    FAIL() << "a key of another mode passed";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("case.yaml:3:10: samples: applies only when mode is orbit, not marching"));
  }
  ParameterSpec bad("bad");
  bad.real("duration", 0, "s", "Simulated time.").only_when("mode", {"marching"});
  EXPECT_THAT(bad.problems().front(), HasSubstr("only_when names 'mode', not an enumeration"));
}
