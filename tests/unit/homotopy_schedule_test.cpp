// optimize's homotopy as data (src/commands/optimize/homotopy_schedule.hpp): the
// steps paper B's scenarios run, written out by hand from the homotopy the
// docs describe (tracking with fictitious forces free, power with them
// penalized then fixed, the wake factor raised, the period freed last).
#include "commands/optimize/homotopy_schedule.hpp"

#include <gtest/gtest.h>

using kitewake::HomotopyStep;
using kitewake::HomotopyWeights;
using kitewake::OptimizeSettings;

namespace {
std::vector<std::string> names(const std::vector<HomotopyStep>& steps) {
  std::vector<std::string> n;
  for (const auto& s : steps) n.push_back(s.name + (s.solve ? "" : " (no solve)"));
  return n;
}
}  // namespace

TEST(HomotopySchedule, NoInductionWithFictitiousForces) {
  OptimizeSettings s;  // the defaults: tracking, power, induction; no wake
  const auto steps = kitewake::homotopy_schedule(s, true);
  EXPECT_EQ(names(steps), (std::vector<std::string>{"tracking", "power (fictitious forces penalized)", "power"}));
  EXPECT_EQ(steps[0].homotopy_controls_free, std::optional<bool>(true));
  EXPECT_EQ(steps[0].period_fixed, std::optional<bool>(true));
  EXPECT_EQ(*steps[0].weights, (HomotopyWeights{0, 1, 1e-3, 0}));
  EXPECT_EQ(steps[1].period_fixed, std::optional<bool>(false));  // no wake: T is free for the power step
  EXPECT_TRUE(steps[1].new_objective_reference);
  EXPECT_FALSE(steps[1].rescale_rows);  // T free: the model's row scales
  EXPECT_EQ(*steps[1].weights, (HomotopyWeights{1, 0, 1000, 0}));
  EXPECT_EQ(steps[2].homotopy_controls_free, std::optional<bool>(false));
  EXPECT_EQ(*steps[2].weights, (HomotopyWeights{1, 0, 0, 0}));
  for (const auto& st : steps) EXPECT_FALSE(st.wake_nlp);
}

TEST(HomotopySchedule, WakeWithThePeriodHeldAndTwoInductionSteps) {
  OptimizeSettings s;
  s.ocp.induction = true;
  s.induction_steps = {0.5, 1.0};
  const auto steps = kitewake::homotopy_schedule(s, true);
  EXPECT_EQ(names(steps), (std::vector<std::string>{"tracking", "power (fictitious forces penalized)", "power",
                                                    "induction 0.5", "induction 1", "period released"}));
  EXPECT_EQ(steps[1].period_fixed, std::optional<bool>(true));  // held at the guess's period for the wake
  EXPECT_TRUE(steps[1].rescale_rows);                          // at the held period: rows rescaled there
  // Onto the wake NLP once, at the first induction step, with a new reference.
  EXPECT_TRUE(steps[3].enter_wake_nlp && steps[3].new_objective_reference && steps[3].lift_wake);
  EXPECT_FALSE(steps[4].enter_wake_nlp || steps[4].new_objective_reference);
  EXPECT_EQ(steps[4].weights->induction, 1.0);
  EXPECT_TRUE(steps[5].wake_nlp);
  EXPECT_EQ(steps[5].period_fixed, std::optional<bool>(false));
  EXPECT_FALSE(steps[5].weights.has_value());  // as the last induction step left them
}

TEST(HomotopySchedule, WakeWithoutAnInductionStepOnlySetsUpTheWakeNlp) {
  OptimizeSettings s;
  s.ocp.induction = true;
  s.hold_period_for_wake = false;
  s.homotopy = {"tracking", "power"};
  const auto steps = kitewake::homotopy_schedule(s, false);
  EXPECT_EQ(names(steps), (std::vector<std::string>{"tracking", "power", "onto the wake NLP (no solve)"}));
  EXPECT_EQ(*steps[0].weights, (HomotopyWeights{0, 1, 0, 0}));  // no fictitious forces to weigh
  EXPECT_TRUE(steps[2].enter_wake_nlp && steps[2].lift_wake);
  EXPECT_EQ(*steps[2].weights, (HomotopyWeights{1, 0, 0, 1}));
}
