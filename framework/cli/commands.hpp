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
// probe, steady, simulate, optimize, sweep: one subcommand per entry of the
// command table (commands/command_table.hpp)
void add_run_commands(CLI::App& app, const GlobalOptions& global);

}  // namespace kitewake::cli
