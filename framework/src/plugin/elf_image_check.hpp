#pragma once
// What the dynamic loader takes on trust in a shared library file: that the
// program headers and the segments they map lie inside the file, and that
// the tables the dynamic section points at are mapped. A library
// cut short (an interrupted copy or download) passes dlopen's own checks and
// then faults (SIGBUS) when a segment's missing pages are touched; the
// loader refuses such a file here, before dlopen sees it.
#include <filesystem>
#include <optional>
#include <string>

namespace kitewake {

// Why `file` must not be handed to dlopen, or nothing: an ELF file of this
// machine's class and byte order whose program headers, loaded segments or
// dynamic section reach past its end, or whose dynamic section (or a table
// it points at) lies outside the memory the segments map. Anything that is
// not such an ELF file (a text file, another class) is left to dlopen,
// which refuses it itself.
std::optional<std::string> elf_image_refusal(const std::filesystem::path& file);

}  // namespace kitewake
