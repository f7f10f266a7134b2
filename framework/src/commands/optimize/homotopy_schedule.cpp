#include "homotopy_schedule.hpp"

#include <fmt/format.h>

namespace kitewake {

namespace {
HomotopyStep named(std::string name) {
  HomotopyStep s;
  s.name = std::move(name);
  return s;
}
}  // namespace

std::vector<HomotopyStep> homotopy_schedule(const OptimizeSettings& settings, bool has_fictitious) {
  const bool wake = settings.ocp.induction;
  const bool hold_period = wake && settings.hold_period_for_wake;
  std::vector<HomotopyStep> steps;
  bool on_wake_nlp = false;
  for (const auto& h : settings.homotopy) {
    if (h == "tracking") {
      // Follow the guess orbit at its period; fictitious forces make it feasible.
      HomotopyStep s = named("tracking");
      s.homotopy_controls_free = has_fictitious;
      s.period_fixed = true;
      s.weights = HomotopyWeights{0, 1, has_fictitious ? 1e-3 : 0.0, 0};
      steps.push_back(s);
    } else if (h == "power") {
      // The objective on; fictitious forces penalized, then fixed at zero.
      HomotopyStep first = named(has_fictitious ? "power (fictitious forces penalized)" : "power");
      first.period_fixed = hold_period;
      first.new_objective_reference = true;
      // At the held period the step walks from the guess to an orbit of 17x
      // its force; with the rows as the model scales them (forces up to 1e7
      // N beside angles) it takes 146 iterations, rescaled at its start 78,
      // to the same optimum (docs/performance.md). With T free it is short
      // already and rescaling moves it to a neighbouring optimum: left alone.
      first.rescale_rows = hold_period;
      first.weights = HomotopyWeights{1, 0, has_fictitious ? settings.fictitious_penalty : 0.0, 0};
      steps.push_back(first);
      if (has_fictitious) {
        HomotopyStep s = named("power");
        s.homotopy_controls_free = false;
        s.weights = HomotopyWeights{1, 0, 0, 0};
        steps.push_back(s);
      }
    } else if (h == "induction" && wake) {
      // The wake factor raised through induction_steps on the wake NLP.
      for (std::size_t k = 0; k < settings.induction_steps.size(); ++k) {
        HomotopyStep s = named(fmt::format("induction {:g}", settings.induction_steps[k]));
        s.wake_nlp = true;
        if (!on_wake_nlp) {
          s.enter_wake_nlp = true;
          s.homotopy_controls_free = false;
          s.new_objective_reference = true;
          on_wake_nlp = true;
        }
        s.weights = HomotopyWeights{1, 0, 0, settings.induction_steps[k]};
        s.lift_wake = true;
        steps.push_back(s);
      }
    }
  }
  if (wake && !on_wake_nlp) {
    // No induction step: the outputs are those of the wake NLP at the iterate.
    HomotopyStep s = named("onto the wake NLP");
    s.wake_nlp = s.enter_wake_nlp = true;
    s.weights = HomotopyWeights{1, 0, 0, 1};
    s.lift_wake = true;
    s.solve = false;
    steps.push_back(s);
  } else if (wake && hold_period) {
    HomotopyStep s = named("period released");
    s.wake_nlp = true;
    s.period_fixed = false;
    steps.push_back(s);
  }
  return steps;
}

}  // namespace kitewake
