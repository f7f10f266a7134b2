// The `kitewake` command line. Exit codes: 0 ok, 1 the run failed, 2 bad input
// (config, data file, plugin library or command line).

#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>

#include "commands.hpp"
#include "kitewake/core/error.hpp"
#include "kitewake/version.hpp"

int main(int argc, char** argv) {
  using kitewake::ExitCode;
  CLI::App app{"kitewake: wake-aware simulation and optimal control of crosswind kites", "kitewake"};
  app.set_version_flag("--version", std::string("kitewake ") + KITEWAKE_VERSION_STRING);
  app.require_subcommand(1);
  kitewake::cli::GlobalOptions global;
  app.add_option("--plugin-path", global.plugin_path,
                 "Extra plugin directory, searched first (repeatable)")
      ->type_name("DIR");
  int exit_code = 0;
  kitewake::cli::add_plugin_commands(app, global, exit_code);
  kitewake::cli::add_run_commands(app, global);
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {
    return app.exit(e);  // --help, --version
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return static_cast<int>(ExitCode::bad_input);
  } catch (const kitewake::InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return static_cast<int>(ExitCode::bad_input);
  } catch (const kitewake::RunError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return static_cast<int>(ExitCode::run_failed);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "kitewake: internal error: %s\n", e.what());
    return static_cast<int>(ExitCode::run_failed);
  }
  return exit_code;
}
