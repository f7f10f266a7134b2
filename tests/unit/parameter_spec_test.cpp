// The parameter spec: its self-checks and the value checks.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "kitewake/core/error.hpp"
#include "kitewake/core/text.hpp"
#include "kitewake/params/parameter_spec.hpp"

using ::testing::HasSubstr;
using namespace kitewake;

TEST(ParameterSpec, WellFormedSpecHasNoProblems) {
  ParameterSpec s("ok");
  s.real("span", 10, "m", "Span.").above(0);
  s.enumeration("mode", {"a", "b"}, "a", "Mode.");
  EXPECT_TRUE(s.problems().empty());
}

TEST(ParameterSpec, ProblemsAreFound) {
  ParameterSpec s("bad");
  s.real("Span", 10, "m", "Bad name.");
  s.real("width", -1, "m", "Default out of range.").above(0);
  s.real("depth", 1, "", "No unit.");
  s.enumeration("mode", {"a", "b"}, "c", "Default not a choice.");
  s.integer("count", 1, "");
  s.integer("count", 2, "Twice.");
  ParamDecl req;
  req.name = "needed";
  req.type = ParamType::real;
  req.unit = "m";
  req.doc = "Required without example.";
  s.add(req);
  const std::string all = join(s.problems(), "\n");
  EXPECT_THAT(all, HasSubstr("'Span': name is not a lower_snake_case identifier"));
  EXPECT_THAT(all, HasSubstr("'width': default or example invalid: -1 is out of range (0, inf)"));
  EXPECT_THAT(all, HasSubstr("'depth': a real needs a unit"));
  EXPECT_THAT(all, HasSubstr("'mode': default or example invalid: 'c' is not one of: a, b"));
  EXPECT_THAT(all, HasSubstr("'count': no doc"));
  EXPECT_THAT(all, HasSubstr("'count': declared twice"));
  EXPECT_THAT(all, HasSubstr("'needed': required but has no example value"));
}

TEST(ParameterSpec, RangeTextShowsOpenAndClosedEnds) {
  ParamDecl d;
  d.type = ParamType::real;
  d.above(0).at_most(1);
  EXPECT_EQ(d.range_text(), "(0, 1]");
  d.at_least(-2).below(3);
  EXPECT_EQ(d.range_text(), "[-2, 3)");
  EXPECT_FALSE(check_value(d, Value{2.5}).has_value());
  EXPECT_EQ(*check_value(d, Value{3.0}), "3 is out of range [-2, 3)");
  EXPECT_EQ(*check_value(d, Value{std::string("x")}), "expected a real number");
}

TEST(Text, EditDistanceAndSuggestions) {
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);
  EXPECT_EQ(edit_distance("", "abc"), 3u);
  EXPECT_EQ(nearest("spna", {"span", "aspect_ratio"}), "span");
  EXPECT_EQ(nearest("zzzzzz", {"span", "aspect_ratio"}), "");
  EXPECT_EQ(nearest("wake_model", {"wake", "solver"}), "wake");
}

// A NUL byte in a quoted value (a CSV cell's, say) ended what() there, and
// with it every later problem of the message; the error keeps it as \x00.
// one_line escapes every control character but keeps the text's other bytes.
TEST(Text, ErrorMessagesCarryEveryByteOfWhatTheyQuote) {
  const InputError e(std::string("a.yaml:1:7: base: 'si\x03\0ngle.yaml' not found\nb.yaml: second", 58));
  EXPECT_EQ(std::string(e.what()), "a.yaml:1:7: base: 'si\x03\\x00ngle.yaml' not found\nb.yaml: second");
  EXPECT_EQ(one_line(std::string("x\ny\tz\x01\0\x7f\xc3\xa9", 10)), "x\\ny\\tz\\x01\\x00\\x7f\xc3\xa9");
}
