#pragma once
// The commands that run a scenario or a sweep file, in one table. The CLI adds
// a subcommand per entry (its file, --out and options), the scenario spec gets
// each entry's section, and `kitewake check` runs, for every section a file
// gives, that command's own checks: what it would validate and construct
// before its first expensive step. Adding a command is one entry in
// src/commands/command_table.cpp and its engine in its own file.

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "kitewake/config/scenario.hpp"
#include "kitewake/config/scenario_schema.hpp"  // scenario_spec, load_scenario

namespace kitewake {

// One call of a command: the file, --out, the entry's extra options by flag
// (e.g. "--points"), and the CLI's --plugin-path directories.
struct CommandCall {
  std::filesystem::path file;
  std::filesystem::path out;
  std::map<std::string, std::string> options;
  std::vector<std::filesystem::path> plugin_dirs;
};

struct CommandOption {
  std::string flag;       // "--points"
  std::string help;
  std::string type_name;  // "P.csv"
  bool required = false;
};

struct CommandEntry {
  std::string name;     // the subcommand, and the scenario section it reads (if section_spec)
  std::string summary;  // one line for --help
  std::string file_help;
  // The section's spec (registered with the scenario schema); nullptr: no section.
  ParameterSpec (*section_spec)() = nullptr;
  // Rules across the scenario's keys that the section brings (e.g. the
  // components a mode needs), added to scenario_spec(); nullptr: none.
  void (*scenario_rules)(ParameterSpec& scenario) = nullptr;
  bool out_is_file = false;                   // --out names a file (probe), else a directory
  std::string out_help;
  std::vector<CommandOption> options;
  // Runs the command and says whether this process wrote --out (false: a
  // worker rank of a sweep under MPI, which only computes). --out is
  // prepared before (created, writable: exit 2 if not), unless
  // prepares_its_output (a sweep prepares it on its rank 0 alone).
  bool (*run)(const CommandCall& call) = nullptr;
  // Everything the command checks before its first expensive step (the
  // rules across keys, the components and data files it reads, the NLP it
  // builds), without running; a line for `check` to print. nullptr: nothing
  // beyond the scenario spec.
  std::string (*check)(const Scenario& scenario) = nullptr;
  bool prepares_its_output = false;  // see run
};

KITEWAKE_API const std::vector<CommandEntry>& command_table();

// The checks of every command whose section `scenario` gives (the entries'
// `check`), with the components constructed: "slot = type" for each
// component, then each command's line.
KITEWAKE_API std::vector<std::string> check_scenario(const Scenario& scenario);

}  // namespace kitewake
