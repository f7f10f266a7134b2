#include "elf_image_check.hpp"

#include <elf.h>
#include <fmt/format.h>

#include <cstring>
#include <fstream>
#include <vector>

namespace kitewake {

namespace {

constexpr unsigned char kNativeData = __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__ ? ELFDATA2LSB : ELFDATA2MSB;

std::string segment_kind(std::uint32_t type) { return type == PT_DYNAMIC ? "dynamic section" : "loaded segment"; }

}  // namespace

std::optional<std::string> elf_image_refusal(const std::filesystem::path& file) {
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(file, ec);
  if (ec) return std::nullopt;  // dlopen says why it cannot read it
  std::ifstream in(file, std::ios::binary);
  Elf64_Ehdr h{};
  if (!in.read(reinterpret_cast<char*>(&h), sizeof h)) return std::nullopt;
  if (std::memcmp(h.e_ident, ELFMAG, SELFMAG) != 0 || h.e_ident[EI_CLASS] != ELFCLASS64 ||
      h.e_ident[EI_DATA] != kNativeData || h.e_phentsize != sizeof(Elf64_Phdr))
    return std::nullopt;  // not this machine's kind of ELF file: dlopen refuses it by name

  const auto cut_short = [&](const std::string& what, std::uint64_t end) {
    return fmt::format("damaged or cut short: its {} ends at byte {}, the file has {} bytes (copy or build it again)",
                       what, end, size);
  };
  // Offsets and sizes are the file's own words: sum them without wrapping.
  const auto end_of = [](std::uint64_t offset, std::uint64_t length) {
    return length > UINT64_MAX - offset ? UINT64_MAX : offset + length;
  };
  const std::uint64_t table_end = end_of(h.e_phoff, std::uint64_t{h.e_phnum} * sizeof(Elf64_Phdr));
  if (table_end > size) return cut_short("program header table", table_end);

  std::vector<Elf64_Phdr> headers(h.e_phnum);
  in.seekg(static_cast<std::streamoff>(h.e_phoff));
  if (!in.read(reinterpret_cast<char*>(headers.data()),
               static_cast<std::streamsize>(headers.size() * sizeof(Elf64_Phdr))))
    return cut_short("program header table", table_end);
  for (std::size_t i = 0; i < headers.size(); ++i) {
    const Elf64_Phdr& p = headers[i];
    if (p.p_type != PT_LOAD && p.p_type != PT_DYNAMIC) continue;
    const std::uint64_t end = end_of(p.p_offset, p.p_filesz);
    if (end > size) return cut_short(fmt::format("{} {}", segment_kind(p.p_type), i), end);
    if (p.p_type == PT_LOAD && p.p_filesz > p.p_memsz)
      return fmt::format("damaged: its loaded segment {} holds {} bytes of the file in {} bytes of memory "
                         "(copy or build it again)", i, p.p_filesz, p.p_memsz);
  }
  return std::nullopt;
}

}  // namespace kitewake
