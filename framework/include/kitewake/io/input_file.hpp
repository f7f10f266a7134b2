#pragma once
// Input files (scenarios, CSV tables, warm starts) are read whole, and only
// when they are regular files of bounded size: a FIFO, a device or a file
// that never ends would otherwise hang a command, and a line of unbounded
// length would exhaust memory. Refusals are InputErrors (exit 2) naming the file.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>

#include "kitewake/core/export.hpp"

namespace kitewake {

inline constexpr std::uintmax_t kMaxInputFileBytes = 256u << 20;  // 256 MiB
inline constexpr std::size_t kMaxInputLineBytes = 1u << 20;       // 1 MiB, for line-oriented text

struct InputLimits {
  std::uintmax_t max_bytes = kMaxInputFileBytes;
  std::size_t max_line_bytes = kMaxInputLineBytes;  // 0: no line limit (e.g. compact JSON)
};

// The whole content of `file`. `role` names what the file is for in the
// message (e.g. "optimize.warm_start"); empty: the file alone.
KITEWAKE_API std::string read_input_file(const std::filesystem::path& file, const std::string& role = {},
                                         InputLimits limits = {});

}  // namespace kitewake
