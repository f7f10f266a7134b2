// kitewake optimize FILE.yaml --out DIR

#include <fmt/format.h>

#include "commands.hpp"
#include "kitewake/commands/optimize.hpp"

namespace kitewake::cli {

void add_optimize_command(CLI::App& app, const GlobalOptions& global) {
  auto* opt = app.add_subcommand(
      "optimize", "Wake-aware periodic optimal control (paper B Sect. 5-6): summary.json, trajectory.csv, "
                  "solution.json, orbit.csv (simulate input), orbit.png, induced_velocity.png");
  static std::string file, out;
  opt->add_option("FILE", file, "Scenario YAML file with an 'optimize:' section")->required();
  opt->add_option("--out", out, "Output directory")->required()->type_name("DIR");
  opt->callback([&global] {
    const Scenario sc = load_scenario(file, {global.plugin_path.begin(), global.plugin_path.end()});
    run_optimize(sc, out);
    fmt::print("{}: wrote {}\n", file, out);
  });
}

}  // namespace kitewake::cli
