#pragma once
// A solution file (solution.json of an earlier run) read onto an NLP by
// variable name: the point, and the multipliers when every row matches.

#include <filesystem>
#include <string>
#include <vector>

#include "kitewake/interfaces/nlp_backend.hpp"
#include "kitewake/ocp/block_nlp.hpp"

namespace kitewake {

// Values for `nlp`'s variables from (names, values); missing ones keep their
// initial value. Returns the count of missing ones.
int by_name(const std::vector<std::string>& names, const std::vector<double>& values, const BlockNlp& nlp,
            std::vector<double>& x, std::string* first_missing = nullptr);
std::vector<std::string> names_of(const BlockNlp& nlp);

struct WarmStartFile {
  std::vector<double> x;
  double objective_reference = 0;
  int missing = 0;  // variables of this problem not in the file
  bool has_multipliers = false;
  NlpWarmStart warm;  // scaled for `nlp`
};

// InputError (naming optimize.warm_start) for a file that is not a solution
// or shares no variable with `nlp`.
WarmStartFile read_warm_start(const std::filesystem::path& file, const BlockNlp& nlp);

}  // namespace kitewake
