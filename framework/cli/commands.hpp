#pragma once
// The subcommands of the `kitewake` CLI. Each returns the process exit code
// and throws InputError / RunError / PluginError for main() to report.

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace kitewake::cli {

struct GlobalOptions {
  std::vector<std::string> plugin_path;  // --plugin-path, before KITEWAKE_PLUGIN_PATH
};

// plugins, describe, docs, check
void add_plugin_commands(CLI::App& app, const GlobalOptions& global, int& exit_code);
// probe
void add_probe_command(CLI::App& app, const GlobalOptions& global);
// steady
void add_steady_command(CLI::App& app, const GlobalOptions& global);
// simulate
void add_simulate_command(CLI::App& app, const GlobalOptions& global);
// kitewake optimize FILE.yaml --out DIR
void add_optimize_command(CLI::App& app, const GlobalOptions& global);
// kitewake sweep FILE.yaml --out DIR
void add_sweep_command(CLI::App& app, const GlobalOptions& global);

}  // namespace kitewake::cli
