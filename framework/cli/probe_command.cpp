// kitewake probe FILE.yaml --points P.csv --out U.csv

#include <fmt/format.h>

#include "commands.hpp"
#include "kitewake/commands/probe.hpp"

namespace kitewake::cli {

void add_probe_command(CLI::App& app, const GlobalOptions& global) {
  auto* probe = app.add_subcommand("probe", "Induced velocity of a configured wake at field points");
  static std::string file, points, out;
  probe->add_option("FILE", file, "Scenario YAML file with a 'probe:' section")->required();
  probe->add_option("--points", points, "CSV of field points, header x,y,z")->required()->type_name("P.csv");
  probe->add_option("--out", out, "Output CSV, header x,y,z,ux,uy,uz")->required()->type_name("U.csv");
  probe->callback([&global] {
    const Scenario sc = load_scenario(file, {global.plugin_path.begin(), global.plugin_path.end()});
    run_probe(sc, points, out);
    fmt::print("{}: wrote {}\n", file, out);
  });
}

}  // namespace kitewake::cli
