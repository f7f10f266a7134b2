// The table of commands that run a scenario or a sweep file
// (commands/command_table.hpp): one entry per command, its section registered
// with the scenario schema (config/scenario_schema.hpp), and `check`'s
// per-command checks.

#include "kitewake/commands/command_table.hpp"

#include <fmt/format.h>

#include <cstdlib>

#include "kitewake/commands/optimize.hpp"
#include "kitewake/commands/probe.hpp"
#include "kitewake/commands/simulate.hpp"
#include "kitewake/commands/steady.hpp"
#include "kitewake/commands/sweep.hpp"
#include "kitewake/core/error.hpp"

namespace fs = std::filesystem;

namespace kitewake {

namespace {

Scenario load(const CommandCall& call) { return load_scenario(call.file, call.plugin_dirs); }

bool run_probe_call(const CommandCall& call) {
  run_probe(load(call), call.options.at("--points"), call.out);
  return true;
}
bool run_steady_call(const CommandCall& call) {
  run_steady(load(call), call.out);
  return true;
}
bool run_simulate_call(const CommandCall& call) {
  run_simulate(load(call), call.out);
  return true;
}
bool run_optimize_call(const CommandCall& call) {
  run_optimize(load(call), call.out);
  return true;
}
bool run_sweep_call(const CommandCall& call) {
  SweepOptions o;
  if (const auto it = call.options.find("--workers"); it != call.options.end() && !it->second.empty()) {
    char* end = nullptr;
    const long n = std::strtol(it->second.c_str(), &end, 10);
    if (*end != '\0' || n < 0) throw InputError("--workers " + it->second + ": expected a count (0: one per core)");
    o.workers = static_cast<int>(n);
  }
  o.executable = fs::canonical("/proc/self/exe");
  return run_sweep(call.file, call.out, o);
}

std::string check_probe(const Scenario& sc) {
  probe_velocities(sc, {}, Stage::check);
  return "probe: mode, components and data files checked";
}
std::string check_steady(const Scenario& sc) {
  run_steady(sc, {}, Stage::check);
  return "steady: lift coefficients and models checked";
}
std::string check_simulate(const Scenario& sc) {
  run_simulate(sc, {}, Stage::check);
  return "simulate: mode, components and data files checked";
}
std::string check_optimize(const Scenario& sc) {
  run_optimize(sc, {}, Stage::check);
  return "optimize: settings, components and NLPs checked";
}

}  // namespace

const std::vector<CommandEntry>& command_table() {
  static const std::vector<CommandEntry> table{
      {.name = "probe",
       .summary = "Induced velocity of a configured wake at field points",
       .file_help = "Scenario YAML file with a 'probe:' section",
       .section_spec = probe_spec,
       .scenario_rules = probe_scenario_rules,
       .out_is_file = true,
       .out_help = "Output CSV, header x,y,z,ux,uy,uz",
       .options = {{"--points", "CSV of field points, header x,y,z", "P.csv", true}},
       .run = run_probe_call,
       .check = check_probe},
      {.name = "steady",
       .summary = "Glide ratio of a wing on a steady circular orbit (paper T models)",
       .file_help = "Scenario YAML file with a 'steady:' section",
       .section_spec = steady_spec,
       .scenario_rules = steady_scenario_rules,
       .out_help = "Output directory (steady.csv, glide_ratio.png)",
       .options = {},
       .run = run_steady_call,
       .check = check_steady},
      {.name = "simulate",
       .summary = "Wake of wings on a prescribed periodic orbit: induced velocities, loads, field maps. Trajectory "
                  "CSV header: t,x1,y1,z1,CL1,psi1[,x2,y2,z2,CL2,psi2][,xa,ya,za]",
       .file_help = "Scenario YAML file with a 'simulate:' section",
       .section_spec = simulate_spec,
       .scenario_rules = simulate_scenario_rules,
       .out_help = "Output directory",
       .options = {},
       .run = run_simulate_call,
       .check = check_simulate},
      {.name = "optimize",
       .summary = "Wake-aware periodic optimal control (paper B Sect. 5-6): summary.json, trajectory.csv, "
                  "solution.json, orbit.csv (simulate input), orbit.png, orbit_3d.png, induced_velocity.png",
       .file_help = "Scenario YAML file with an 'optimize:' section",
       .section_spec = optimize_spec,
       .scenario_rules = optimize_scenario_rules,
       .out_help = "Output directory",
       .options = {},
       .run = run_optimize_call,
       .check = check_optimize},
      {.name = "sweep",
       .summary = "Runs `optimize` over variations of a scenario (resumable, parallel, MPI-aware): "
                  "results.csv/json, tradeoff.png (paper B Fig. 11)",
       .file_help = "Sweep YAML file (base, mode, vary)",
       .out_help = "Output directory (reused: finished cases are not run again)",
       .options = {{"--workers", "Local worker processes (default: one per core; not used under MPI)", "N", false}},
       .run = run_sweep_call,
       .prepares_its_output = true},
  };
  return table;
}

namespace {
// Each command's section, registered with the scenario schema when the
// library loads (before anything can read a scenario).
[[maybe_unused]] const bool sections_registered = [] {
  for (const auto& c : command_table())
    if (c.section_spec) register_scenario_section({c.name, c.section_spec, c.scenario_rules});
  return true;
}();
}  // namespace

std::vector<std::string> check_scenario(const Scenario& sc) {
  std::vector<std::string> lines = construct_components(sc);
  for (const auto& c : command_table())
    if (c.section_spec && c.check && sc.has(c.name)) lines.push_back(c.check(sc));
  return lines;
}

}  // namespace kitewake
