#pragma once
// Results are written atomically: to a temporary file in the same directory,
// then renamed over the target, so a reader (or a crash) never sees half a file.

#include <filesystem>
#include <string_view>

#include "kitewake/core/export.hpp"

namespace kitewake {

// Throws RunError naming the file if it cannot be written.
KITEWAKE_API void write_file_atomically(const std::filesystem::path& file, std::string_view content);

}  // namespace kitewake
