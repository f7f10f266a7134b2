// kitewake simulate FILE.yaml --out DIR

#include <fmt/format.h>

#include "commands.hpp"
#include "kitewake/commands/simulate.hpp"

namespace kitewake::cli {

void add_simulate_command(CLI::App& app, const GlobalOptions& global) {
  auto* sim = app.add_subcommand(
      "simulate",
      "Wake of wings on a prescribed periodic orbit: induced velocities, loads, field maps. Trajectory CSV header: "
      "t,x1,y1,z1,CL1,psi1[,x2,y2,z2,CL2,psi2][,xa,ya,za]");
  static std::string file, out;
  sim->add_option("FILE", file, "Scenario YAML file with a 'simulate:' section")->required();
  sim->add_option("--out", out, "Output directory")->required()->type_name("DIR");
  sim->callback([&global] {
    const Scenario sc = load_scenario(file, {global.plugin_path.begin(), global.plugin_path.end()});
    run_simulate(sc, out);
    fmt::print("{}: wrote {}\n", file, out);
  });
}

}  // namespace kitewake::cli
