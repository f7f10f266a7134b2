#pragma once
// What `kitewake optimize` writes (see commands/optimize.hpp for the list),
// one function per file: trajectory.csv, solution.json, summary.json,
// orbit.csv and the plots. A failed step writes the same files from its last
// iterate. Private to the commands.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "kitewake/io/plot.hpp"
#include "kitewake/ocp/periodic_ocp.hpp"
#include "../run_summary.hpp"

namespace kitewake {

// One homotopy step as it ran.
struct StepReport {
  std::string name;
  NlpResult result;
  double wall_s = 0;
  bool final_nlp = false;  // solved on the NLP of the result (the wake NLP with induction)
  EvaluationTiming timing;  // the solver's calls into the NLP during the step
};

// What write_outputs wrote, for a caller in code (OptimizeResult): the
// trajectory it was made from and the two JSON files' texts, not read back.
struct WrittenOutputs {
  OcpTrajectory trajectory;
  std::string summary_json, solution_json;
};

// Whether the layout's roles give orbit.csv (simulate's trajectory format):
// every wing's position, C_L and roll, at most two wings.
bool writes_orbit_csv(const DaeLayout& L);

// Every output file of a run from the iterate x on `ocp` (the NLP of the
// last step); the figures by `plots` when it is given and unused.
// `air_density`: the dynamics' setting, for summary.json's momentum balance
// (none without one).
WrittenOutputs write_outputs(const std::filesystem::path& out, const PeriodicOcp& ocp, const std::vector<double>& x,
                   const std::vector<StepReport>& steps, double wall_s, const std::string& status,
                   const std::optional<RunWarmStart>& warm_start, std::optional<double> air_density,
                   PlotProcess* plots = nullptr);

}  // namespace kitewake
