// kitewake steady FILE.yaml --out DIR

#include <fmt/format.h>

#include "commands.hpp"
#include "kitewake/commands/steady.hpp"

namespace kitewake::cli {

void add_steady_command(CLI::App& app, const GlobalOptions& global) {
  auto* steady = app.add_subcommand("steady", "Glide ratio of a wing on a steady circular orbit (paper T models)");
  static std::string file, out;
  steady->add_option("FILE", file, "Scenario YAML file with a 'steady:' section")->required();
  steady->add_option("--out", out, "Output directory (steady.csv, glide_ratio.png)")->required()->type_name("DIR");
  steady->callback([&global] {
    const Scenario sc = load_scenario(file, {global.plugin_path.begin(), global.plugin_path.end()});
    run_steady(sc, out);
    fmt::print("{}: wrote {}/steady.csv and {}/glide_ratio.png\n", file, out, out);
  });
}

}  // namespace kitewake::cli
