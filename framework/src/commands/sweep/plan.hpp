#pragma once
// A sweep's plan, before anything runs: the sweep file read into SweepFile,
// its cases (one at a time from a base, or the cartesian grid) and the
// neighbour each case is warm-started from. Private to the sweep command;
// exported for its unit tests.

#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "kitewake/commands/sweep.hpp"
#include "kitewake/core/export.hpp"
#include "kitewake/params/value.hpp"

namespace kitewake {

struct Change {
  std::string key, value;  // dotted key, YAML scalar text
};

struct Case {
  int index = 0;
  std::vector<Change> changes;  // empty: the base case
  std::string label;
  int parent = -1;  // the neighbour it is warm-started from (-1: none)
};

struct SweepFile {
  std::filesystem::path base;
  std::string mode = "one_at_a_time";
  bool include_base = true;
  int workers = 0;
  // neighbour: from the case's neighbour; tangent: the same plus the
  // first-order step along a setting carried as a parameter; none.
  std::string warm_start = "neighbour";
  bool warm_starts() const { return warm_start != "none"; }
  bool tangent() const { return warm_start == "tangent"; }
  std::vector<std::pair<std::string, std::vector<std::string>>> vary;
  std::vector<std::string> labels;  // paired: one per case
  // The E of tradeoff.png: over the force and T (paper B's figures) or over
  // the force and theta of Eq. 6 (default); results.csv has both.
  bool figure_error_force_and_period = false;
  // Under MPI: seconds without a heartbeat after which a rank counts as lost.
  double rank_timeout = 60;
};

// Reads and validates a sweep file against sweep_spec() (commands/sweep.hpp;
// InputError with file:line:col), each key bound once to its SweepFile field;
// `base` comes back absolute.
KITEWAKE_API SweepFile read_sweep(const std::filesystem::path& file);
// The cases, in order: one at a time (the base first if included), the
// cartesian grid with the last key varying fastest, or paired (case k the
// k-th value of every key, after the base if included).
KITEWAKE_API std::vector<Case> make_cases(const SweepFile& sweep);
// Each case's neighbour (Case::parent), fixed before anything runs. One at a
// time reads the base scenario for the base values of the varied keys.
KITEWAKE_API void assign_neighbours(std::vector<Case>& cases, const SweepFile& sweep);
// The key and the step from case `from` to case `to` when they differ in one
// numeric key alone (a case's value: its change, else the base scenario's).
KITEWAKE_API std::optional<std::pair<std::string, double>> single_step(const Case& from, const Case& to,
                                                                       const Parameters& base);

}  // namespace kitewake
