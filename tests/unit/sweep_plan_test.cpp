// A sweep's plan (src/commands/sweep/plan.hpp): the cases a sweep file gives
// and the neighbour each is warm-started from, against the rules written out
// by hand for small files.
#include "commands/sweep/plan.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "kitewake/core/error.hpp"
#include "test_paths.hpp"

namespace fs = std::filesystem;
using kitewake::Case;

namespace {
fs::path write(const std::string& name, const std::string& text) {
  const fs::path dir = fs::temp_directory_path() / "kitewake_sweep_plan_test";
  fs::create_directories(dir);
  std::ofstream(dir / name) << text;
  return dir / name;
}

std::vector<int> parents(const std::vector<Case>& cases) {
  std::vector<int> p;
  for (const auto& c : cases) p.push_back(c.parent);
  return p;
}
}  // namespace

TEST(SweepPlan, RangesExpandToTheirValues) {
  const auto s = kitewake::read_sweep(write("ranges.yaml", "base: b.yaml\nmode: cartesian\nvary:\n"
                                                           "  a: {from: 2, to: 3, step: 1}\n  b: {from: 0, to: 1, count: 3}\n"));
  ASSERT_EQ(s.vary.size(), 2u);
  EXPECT_EQ(s.vary[0].second, (std::vector<std::string>{"2", "3"}));
  EXPECT_EQ(s.vary[1].second, (std::vector<std::string>{"0", "0.5", "1"}));
  EXPECT_TRUE(s.base.is_absolute());
}

TEST(SweepPlan, BadKeysNameTheirPlace) {
  try {
    kitewake::read_sweep(write("bad.yaml", "base: b.yaml\nvary:\n  a: {from: 1, to: 2, size: 3}\n"));
    FAIL() << "no error";
  } catch (const kitewake::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.yaml:3:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("unknown key 'size'"), std::string::npos) << e.what();
  }
}

TEST(SweepPlan, CartesianCasesChainAlongTheFirstKey) {
  // a in {1, 2}, b in {x, y, z}: index = 3 i_a + i_b; each case's neighbour is
  // one step back in the first key not at its first value.
  const auto s = kitewake::read_sweep(write("grid.yaml", "base: b.yaml\nmode: cartesian\nvary:\n  a: [1, 2]\n  b: [x, y, z]\n"));
  auto cases = kitewake::make_cases(s);
  ASSERT_EQ(cases.size(), 6u);
  EXPECT_EQ(cases[4].label, "a=2, b=y");
  kitewake::assign_neighbours(cases, s);
  EXPECT_EQ(parents(cases), (std::vector<int>{-1, 0, 1, 0, 1, 2}));
}

TEST(SweepPlan, NoNeighbourAcrossTheInduction) {
  // The power curve's grid: wind in {14, 12}, induction in {false, true}.
  // (14, true) would step back to (14, false), whose no-induction solution
  // lacks the wake's variables: it starts from the homotopy at once.
  const auto s = kitewake::read_sweep(write("curve.yaml", "base: b.yaml\nmode: cartesian\nvary:\n"
                                                          "  dynamics.wind_speed: [14, 12]\n  optimize.induction: [false, true]\n"));
  auto cases = kitewake::make_cases(s);
  ASSERT_EQ(cases.size(), 4u);
  EXPECT_EQ(cases[1].label, "dynamics.wind_speed=14, optimize.induction=true");
  kitewake::assign_neighbours(cases, s);
  EXPECT_EQ(parents(cases), (std::vector<int>{-1, -1, 0, 1}));
}

TEST(SweepPlan, OneAtATimeFansOutFromTheBaseValue) {
  // The base's wind speed is the dual kite's default, 11.979 m/s: 11 and 13
  // start from the base, 10 from 11 and 14 from 13 (the nearest value between
  // a case's and the base's).
  const std::string base = std::string(test_paths::source_dir) + "/tests/integration/configs/optimize_small_ipopt.yaml";
  const auto s = kitewake::read_sweep(write("fan.yaml", "base: " + base + "\nvary:\n  dynamics.wind_speed: [11, 10, 13, 14]\n"));
  auto cases = kitewake::make_cases(s);
  ASSERT_EQ(cases.size(), 5u);
  EXPECT_EQ(cases[0].label, "base");
  kitewake::assign_neighbours(cases, s);
  EXPECT_EQ(parents(cases), (std::vector<int>{-1, 0, 1, 0, 3}));
}

// Paired: case k takes the k-th value of every key (after the base), with
// its label; ~ is kept as the text that removes the key; every case starts
// from the base. Lists of different lengths, and labels that do not match
// the cases, are errors at their line.
TEST(SweepPlan, PairedCasesTakeTheKthValueOfEveryKey) {
  const auto s = kitewake::read_sweep(write("paired.yaml", "base: b.yaml\nmode: paired\nlabels: [one, two]\nvary:\n"
                                                           "  wake: [hybrid, gaunaa]\n  convection: [far, ~]\n"));
  auto cases = kitewake::make_cases(s);
  ASSERT_EQ(cases.size(), 3u);
  EXPECT_EQ(cases[0].label, "base");
  EXPECT_EQ(cases[2].label, "two");
  ASSERT_EQ(cases[2].changes.size(), 2u);
  EXPECT_EQ(cases[2].changes[0].value, "gaunaa");
  EXPECT_EQ(cases[2].changes[1].value, "~");
  kitewake::assign_neighbours(cases, s);
  EXPECT_EQ(parents(cases), (std::vector<int>{-1, 0, 0}));
  try {
    kitewake::read_sweep(write("paired_bad.yaml", "base: b.yaml\nmode: paired\nlabels: [one]\nvary:\n"
                                                  "  a: [1, 2]\n  b: [1]\n"));
    FAIL() << "lists of different lengths passed";
  } catch (const kitewake::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("paired: every key needs as many values (a has 2, b has 1)"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("paired_bad.yaml:3:9: labels: 1 labels for 2 cases"), std::string::npos)
        << e.what();
  }
}

// The step between neighbouring cases for the tangent predictor: one numeric
// key that differs (the other keys equal, numbers or not), else none.
TEST(SweepPlan, SingleStepBetweenNeighbours) {
  const kitewake::Parameters base;  // no base values: every key is given by the cases
  const Case a{0, {{"dynamics.wind_speed", "8"}, {"optimize.induction", "false"}}, "", -1};
  const Case b{1, {{"dynamics.wind_speed", "9.5"}, {"optimize.induction", "false"}}, "", 0};
  const Case c{2, {{"dynamics.wind_speed", "9.5"}, {"optimize.induction", "true"}}, "", 0};
  const auto s = kitewake::single_step(a, b, base);
  ASSERT_TRUE(s.has_value());
  EXPECT_EQ(s->first, "dynamics.wind_speed");
  EXPECT_DOUBLE_EQ(s->second, 1.5);
  EXPECT_FALSE(kitewake::single_step(a, c, base).has_value());  // two keys differ, one not a number
  EXPECT_FALSE(kitewake::single_step(b, c, base).has_value());  // the one that differs is not a number
}
