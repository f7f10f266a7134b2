#pragma once
// Results are written atomically: to a temporary file in the same directory,
// then renamed over the target, so a reader (or a crash) never sees half a file.

#include <filesystem>
#include <string_view>

#include "kitewake/core/export.hpp"

namespace kitewake {

// Throws RunError naming the file if it cannot be written.
KITEWAKE_API void write_file_atomically(const std::filesystem::path& file, std::string_view content);

// Creates a command's output directory (and its parents) and makes sure a
// file can be written in it, before any work is done: a path that cannot be
// a writable directory (under an existing file, without permission) is bad
// input, an InputError naming `option` and the path (exit 2), not a run that
// fails at its end.
KITEWAKE_API void prepare_output_directory(const std::filesystem::path& dir, const std::string& option = "--out");

}  // namespace kitewake
