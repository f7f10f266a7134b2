// The `kitewake` command line. Exit codes: 0 ok, 1 the run failed, 2 bad input
// (config, data file, plugin library or command line).

#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <cstdlib>
#include <exception>

#include "commands.hpp"
#include "kitewake/core/error.hpp"
#include "kitewake/version.hpp"

int main(int argc, char** argv) {
  // OpenMP's threads wait for the next parallel region by spinning
  // (libgomp's default), which on a loaded machine takes the cores the other
  // work needs: beside a second solve the NI run took 3.8 s on 2 threads and
  // 2.7 s on one; waiting passively, 2.7 s on 2 threads, and alone 5 % less
  // than spinning (docs/performance.md). libgomp reads OMP_WAIT_POLICY when it
  // is loaded, before main, so the program sets it and runs itself again,
  // once; a caller's own setting is kept.
  if (!std::getenv("OMP_WAIT_POLICY") && setenv("OMP_WAIT_POLICY", "passive", 1) == 0) {
    execv("/proc/self/exe", argv);  // returns only if it failed: then go on as we are
  }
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
