#pragma once
// A solution (solution.json of an earlier run) read onto an NLP by variable
// name: the point, and the multipliers when every row matches.

#include <filesystem>
#include <string>
#include <vector>

#include "kitewake/commands/optimize.hpp"
#include "kitewake/interfaces/nlp_backend.hpp"
#include "kitewake/ocp/block_nlp.hpp"

namespace kitewake {

// Values for `nlp`'s variables from (names, values); missing ones keep their
// initial value. Returns the count of missing ones.
int by_name(const std::vector<std::string>& names, const std::vector<double>& values, const BlockNlp& nlp,
            std::vector<double>& x, std::string* first_missing = nullptr);
std::vector<std::string> names_of(const BlockNlp& nlp);

// A solution and where it came from, for messages: solution.json of an
// earlier run (optimize.warm_start), or a solution handed over in code (the
// Python module's optimize(warm_start=...)).
struct WarmStartSource {
  std::string origin;  // the file, or a description
  OcpSolution solution;
};
KITEWAKE_API WarmStartSource warm_start_file(const std::filesystem::path& file);

// The names and bounds of an NLP's variables and rows, as a hex digest (FNV-1a
// over names and the bounds' bit patterns): equal digests, equal problems up
// to what their functions compute.
KITEWAKE_API std::string problem_digest(const BlockNlp& nlp);

struct WarmStartPoint {
  std::vector<double> x;
  double objective_reference = 0;
  int missing = 0;  // variables of this problem not in the solution
  bool has_multipliers = false;
  // The solution is this problem's own (a restart): the same digest, and
  // every row computes at x what it did there (to 1e-9 in the row's scale).
  // Else it is a neighbour's, and its start is given room off its bounds.
  bool same_problem = false;
  NlpWarmStart warm;  // scaled for `nlp`
};

// InputError (naming optimize.warm_start) for a text that is not a solution
// or shares no variable with `nlp`.
KITEWAKE_API WarmStartPoint read_warm_start(const WarmStartSource& source, const BlockNlp& nlp);

}  // namespace kitewake
