// The run summary optimize writes and sweep reads (src/commands/run_summary.hpp):
// what is written is read back, and the per-iteration figures of the final NLP
// are those of paper B's t_CPU comparison.
#include "commands/run_summary.hpp"

#include <gtest/gtest.h>

using kitewake::RunStep;
using kitewake::RunSummary;

namespace {
RunSummary example() {
  RunSummary s;
  s.status = "solved";
  s.steps = {RunStep{"tracking", "solved", "Solve_Succeeded", 40, 2.0, 2.5, false, 1.0},
             RunStep{"induction", "solved", "Solve_Succeeded", 30, 6.0, 6.6, true, -3.9e6},
             RunStep{"free_period", "solved", "Solve_Succeeded", 10, 4.0, 4.4, true, -3.93e6}};
  s.iterations = 80, s.cpu_s = 12.0, s.wall_s = 14.0;
  s.variables = 6000, s.constraints = 5900, s.jacobian_nonzeros = 123456, s.wake_blocks = 777;
  s.objective = "reel_out_power";
  s.objective_unit = "W";
  s.avg_objective = 1.25e6;
  s.avg_tether_force_N = 3933.7e3;
  s.avg_airspeed_mps = 129.9;
  s.half_period_s = 3.21;
  s.parameters = {{"l_t", 590.1}, {"d_t", 0.0466}};
  s.warm_start = kitewake::RunWarmStart{"/tmp/solution.json", false, "its solve failed; the homotopy ran instead"};
  return s;
}
}  // namespace

TEST(RunSummary, WhatOptimizeWritesSweepReadsBack) {
  const RunSummary s = example();
  nlohmann::json j;
  write_run_summary(s, j);
  const RunSummary r = kitewake::read_run_summary(j);
  EXPECT_EQ(r.status, "solved");
  ASSERT_EQ(r.steps.size(), 3u);
  EXPECT_EQ(r.steps[1].step, "induction");
  EXPECT_TRUE(r.steps[2].final_nlp);
  EXPECT_EQ(r.iterations, 80);
  EXPECT_EQ(r.wake_blocks, 777);
  EXPECT_EQ(r.objective, "reel_out_power");
  EXPECT_EQ(r.objective_unit, "W");
  EXPECT_EQ(*r.avg_objective, 1.25e6);
  // The objective's average also by its own name and unit.
  EXPECT_EQ(j["avg_reel_out_power_W"].get<double>(), 1.25e6);
  EXPECT_EQ(*r.avg_tether_force_N, 3933.7e3);  // exact: JSON keeps doubles to round trip
  EXPECT_EQ(*r.half_period_s, 3.21);
  EXPECT_FALSE(r.period_s.has_value());
  EXPECT_EQ(r.parameters.at("d_t"), 0.0466);
  ASSERT_TRUE(r.warm_start.has_value());
  EXPECT_EQ(r.warm_start->used, std::optional<bool>(false));
  EXPECT_EQ(r.warm_start->note, "its solve failed; the homotopy ran instead");
}

TEST(RunSummary, PerIterationCostIsOverTheFinalNlpSteps) {
  // Final steps: 30 + 10 iterations, 10 s CPU, 11 s wall (by hand).
  const RunSummary s = example();
  EXPECT_EQ(s.final_nlp_iterations(), 40);
  EXPECT_DOUBLE_EQ(s.cpu_per_final_iteration(), 0.25);
  EXPECT_DOUBLE_EQ(s.wall_per_final_iteration(), 0.275);
  // No step marked final (a no-induction run's summary): the last step.
  RunSummary ni = s;
  for (auto& st : ni.steps) st.final_nlp = false;
  EXPECT_EQ(ni.final_nlp_iterations(), 10);
  EXPECT_DOUBLE_EQ(ni.cpu_per_final_iteration(), 0.4);
}

TEST(RunSummary, AFileThatIsNotASummaryReadsAsFailed) {
  EXPECT_EQ(kitewake::read_run_summary(nlohmann::json()).status, "failed");
  EXPECT_EQ(kitewake::read_run_summary(nlohmann::json::parse(R"({"status": "solved", "iterations": "many"})")).status,
            "failed");
}

TEST(RunSummary, ObjectiveKeysSpellTheUnitAsTheFixedKeysDo) {
  EXPECT_EQ(kitewake::objective_key("tether_force", "N"), "avg_tether_force_N");
  EXPECT_EQ(kitewake::objective_key("airspeed", "m/s"), "avg_airspeed_mps");
  EXPECT_EQ(kitewake::objective_key("reel_out_power", "W"), "avg_reel_out_power_W");
  EXPECT_EQ(kitewake::objective_key("rate", "m/s^2"), "avg_rate_mps2");
}
