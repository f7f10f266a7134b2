// kitewake sweep FILE.yaml --out DIR [--workers N]

#include <fmt/format.h>

#include <filesystem>

#include "commands.hpp"
#include "kitewake/commands/sweep.hpp"

namespace kitewake::cli {

void add_sweep_command(CLI::App& app, const GlobalOptions& global) {
  (void)global;
  auto* sw = app.add_subcommand(
      "sweep", "Runs `optimize` over variations of a scenario (resumable, parallel, MPI-aware): results.csv/json, "
               "tradeoff.png (paper B Fig. 11)");
  static std::string file, out;
  static int workers = 0;
  sw->add_option("FILE", file, "Sweep YAML file (base, mode, vary)")->required();
  sw->add_option("--out", out, "Output directory (reused: finished cases are not run again)")->required()->type_name("DIR");
  sw->add_option("--workers", workers, "Local worker processes (default: cores / MPI ranks)");
  sw->callback([] {
    SweepOptions o;
    o.workers = workers;
    o.executable = std::filesystem::canonical("/proc/self/exe");
    run_sweep(file, out, o);
  });
}

}  // namespace kitewake::cli
