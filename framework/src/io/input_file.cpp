#include "kitewake/io/input_file.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>

#include "kitewake/core/error.hpp"
#include "kitewake/core/text.hpp"

namespace fs = std::filesystem;

namespace kitewake {

namespace {
const char* type_name(fs::file_type t) {
  switch (t) {
    case fs::file_type::directory: return "a directory";
    case fs::file_type::fifo: return "a FIFO";
    case fs::file_type::character: return "a character device";
    case fs::file_type::block: return "a block device";
    case fs::file_type::socket: return "a socket";
    default: return "not a regular file";
  }
}
}  // namespace

std::string read_input_file(const fs::path& file, const std::string& role, InputLimits limits) {
  // A path may hold a newline (a quoted value's): escaped, so that the error
  // stays one line that starts with its place.
  const std::string who = one_line(role.empty() ? file.string() : role + ": " + file.string());
  std::error_code ec;
  const fs::file_status st = fs::status(file, ec);  // follows symbolic links
  if (ec || !fs::exists(st)) throw InputError(who + ": cannot open file: no such file");
  if (!fs::is_regular_file(st))
    throw InputError(fmt::format("{}: is {}; an input must be a regular file", who, type_name(st.type())));
  const std::uintmax_t size = fs::file_size(file, ec);
  if (!ec && size > limits.max_bytes)
    throw InputError(fmt::format("{}: {} bytes, more than the {} MiB an input may have", who, size,
                                 limits.max_bytes >> 20));
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(fmt::format("{}: cannot open file: {}", who, std::strerror(errno)));
  // Read at most one byte past the limit: the file may grow while it is read.
  std::string text(static_cast<std::size_t>(std::min(size, limits.max_bytes)), '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<std::size_t>(in.gcount()));
  if (in.peek() != std::char_traits<char>::eof())
    throw InputError(fmt::format("{}: grew while it was read, or is larger than {} MiB", who, limits.max_bytes >> 20));
  if (limits.max_line_bytes > 0) {
    std::size_t start = 0;
    for (int line = 1; start < text.size(); ++line) {
      std::size_t end = text.find('\n', start);
      if (end == std::string::npos) end = text.size();
      if (end - start > limits.max_line_bytes)
        throw InputError(fmt::format("{}:{}: a line of {} bytes, more than the {} KiB a line may have", who, line,
                                     end - start, limits.max_line_bytes >> 10));
      start = end + 1;
    }
  }
  return text;
}

}  // namespace kitewake
