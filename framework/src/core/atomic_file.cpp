#include "kitewake/core/atomic_file.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>

#include "kitewake/core/error.hpp"

namespace kitewake {

void write_file_atomically(const std::filesystem::path& file, std::string_view content) {
  const std::filesystem::path dir = file.has_parent_path() ? file.parent_path() : ".";
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  std::string tmp_name = ".";
  tmp_name.append(file.filename().string()).append(".tmp.").append(std::to_string(::getpid()));
  const std::filesystem::path tmp = dir / tmp_name;
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f) throw RunError(file.string() + ": cannot write: " + std::strerror(errno));
  const bool ok = std::fwrite(content.data(), 1, content.size(), f) == content.size() &&
                  std::fflush(f) == 0 && ::fsync(::fileno(f)) == 0;
  const int err = errno;
  std::fclose(f);
  if (!ok || std::rename(tmp.c_str(), file.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw RunError(file.string() + ": cannot write: " + std::strerror(ok ? errno : err));
  }
}

void prepare_output_directory(const std::filesystem::path& dir, const std::string& option) {
  const std::filesystem::path d = dir.empty() ? "." : dir;
  std::error_code ec;
  std::filesystem::create_directories(d, ec);
  if (ec) throw InputError(option + " " + dir.string() + ": cannot create the directory: " + ec.message());
  if (!std::filesystem::is_directory(d, ec))
    throw InputError(option + " " + dir.string() + ": exists and is not a directory");
  if (::access(d.c_str(), W_OK | X_OK) != 0)
    throw InputError(option + " " + dir.string() + ": cannot write there: " + std::strerror(errno));
}

}  // namespace kitewake
