#pragma once
// The figures of an optimize run that other commands read back: written by
// `optimize` into summary.json and read from it by `sweep` (results.csv,
// paper B Eq. 61), so the keys are named once, here. summary.json holds more
// (averages of every output, the time breakdown, violations), which only
// people read. Private to the commands; exported for its unit test.

#include <nlohmann/json.hpp>

#include "kitewake/core/export.hpp"

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace kitewake {

struct RunStep {
  std::string step;           // homotopy step name
  std::string status;         // NlpStatus text
  std::string solver_status;  // the backend's own words
  int iterations = 0;
  double cpu_s = 0, wall_s = 0;
  bool final_nlp = false;  // solved on the final NLP (the wake NLP of a wake case)
  double objective = 0;
};

struct RunWarmStart {
  std::string file;
  std::optional<bool> used;  // unset: not decided (the run stopped before)
  std::string note;
};

struct RunSummary {
  std::string status = "failed";
  std::vector<RunStep> steps;
  int iterations = 0;
  double cpu_s = 0, wall_s = 0;
  int variables = 0, constraints = 0, jacobian_nonzeros = 0, wake_blocks = 0;
  // The output the run maximized on average (optimize.objective_output) and
  // that average: a sweep's figure of merit and the J of paper B Eq. 61.
  std::string objective;
  std::string objective_unit;  // its SI unit ("" when the model gives none)
  std::optional<double> avg_objective;
  std::optional<double> avg_tether_force_N, avg_airspeed_mps;
  std::optional<double> half_period_s, period_s;  // role reversal: the half period T
  std::map<std::string, double> parameters;       // the design parameters theta by name
  std::optional<RunWarmStart> warm_start;

  // Over the steps on the final NLP (a wake case: its wake steps; paper B's
  // t_CPU compares these), or the last step if none is marked.
  KITEWAKE_API int final_nlp_iterations() const;
  KITEWAKE_API double cpu_per_final_iteration() const;
  KITEWAKE_API double wall_per_final_iteration() const;
};

// summary.json's key of an output's average by its name and unit:
// avg_tether_force_N, avg_reel_out_power_W, avg_airspeed_mps.
KITEWAKE_API std::string objective_key(const std::string& output, const std::string& unit);

// Writes the summary's keys into `j` (the rest of summary.json is left alone).
KITEWAKE_API void write_run_summary(const RunSummary& s, nlohmann::json& j);
// Reads them back; a missing or malformed file gives status "failed".
KITEWAKE_API RunSummary read_run_summary(const nlohmann::json& j);

}  // namespace kitewake
