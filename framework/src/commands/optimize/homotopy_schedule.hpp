#pragma once
// optimize's homotopy as data: the steps the settings ask for, each with the
// changes made to the NLP before it is solved, in the order they are made
// (carry over to the wake NLP, free or fix the homotopy controls, fix or
// free the period, a new objective reference, the rows rescaled, the
// weights, lift the wake).
// HomotopyRun (optimize.cpp) executes the list; a test reads it. Private to the commands;
// exported for its unit test.

#include <optional>
#include <string>
#include <vector>

#include "kitewake/commands/optimize.hpp"
#include "kitewake/core/export.hpp"

namespace kitewake {

struct HomotopyWeights {
  double power = 0, tracking = 0, fictitious = 0, induction = 0;  // OcpWeights' homotopy weights
  bool operator==(const HomotopyWeights&) const = default;
};

struct HomotopyStep {
  std::string name;
  bool wake_nlp = false;        // solved on the wake NLP
  bool enter_wake_nlp = false;  // first carry the iterate over to the wake NLP (by variable name)
  std::optional<bool> homotopy_controls_free;  // free (true) or fix at zero (false) the fictitious forces
  std::optional<bool> period_fixed;            // fix T where it is (true) or free it (false)
  bool new_objective_reference = false;        // the objective's scale from the current iterate
  bool rescale_rows = false;                   // every row's largest Jacobian entry 1 at the current iterate
  std::optional<HomotopyWeights> weights;      // unset: as they were
  bool lift_wake = false;                      // the wake variables from the iterate (Eq. 22, 30)
  bool solve = true;                           // false: only the changes (the final NLP set up)
};

// `has_fictitious`: the model has homotopy controls. With the wake
// (settings.ocp.induction) the induction steps run on the wake NLP.
KITEWAKE_API std::vector<HomotopyStep> homotopy_schedule(const OptimizeSettings& settings, bool has_fictitious);

}  // namespace kitewake
