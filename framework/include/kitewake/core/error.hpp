#pragma once
// Framework exception types. They live in the framework library (their type
// information is exported) so a plugin can throw them and the host can catch
// them. Each maps to one of the CLI's exit codes.

#include <stdexcept>
#include <string>

#include "kitewake/core/export.hpp"

namespace kitewake {

// The process exit codes of the `kitewake` CLI.
enum class ExitCode : int {
  ok = 0,
  run_failed = 1,  // the computation ran and failed (no convergence, integrator failure)
  bad_input = 2,   // the input was wrong: config, CSV, plugin library, command line
};

// Bad input: a config file, a data file, a plugin library or a command line
// that cannot be used. The message is one or more lines, one per error, each
// naming the file (and line) and the reason.
class KITEWAKE_API InputError : public std::runtime_error {
 public:
  // what() is a C string: a NUL byte in the message (a quoted value's) would
  // end the message there, every later problem with it, so it is written
  // as \x00.
  explicit InputError(const std::string& message);
  explicit InputError(const char* message);
  ~InputError() override;
};

// A plugin library that cannot be used (not found, not a plugin, ABI mismatch,
// duplicate name). A kind of bad input.
class KITEWAKE_API PluginError : public InputError {
 public:
  using InputError::InputError;
  ~PluginError() override;
};

// A computation that was set up correctly and failed (exit code 1).
class KITEWAKE_API RunError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
  ~RunError() override;
};

// A reverse-mode tape that reached the budget its owner set
// (AdjointTape::set_limit): not a failure of the plugin's computation, so
// it passes through the plugin boundary unchanged.
class KITEWAKE_API TapeBudgetExceeded : public std::length_error {
 public:
  using std::length_error::length_error;
  ~TapeBudgetExceeded() override;
};

}  // namespace kitewake
