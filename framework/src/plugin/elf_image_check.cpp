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

  const auto damaged = [](const std::string& what) { return "damaged: " + what + " (copy or build it again)"; };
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
  const Elf64_Phdr* dynamic = nullptr;
  for (std::size_t i = 0; i < headers.size(); ++i) {
    const Elf64_Phdr& p = headers[i];
    if (p.p_type != PT_LOAD && p.p_type != PT_DYNAMIC) continue;
    const std::uint64_t end = end_of(p.p_offset, p.p_filesz);
    if (end > size) return cut_short(fmt::format("{} {}", segment_kind(p.p_type), i), end);
    if (p.p_type == PT_LOAD && p.p_filesz > p.p_memsz)
      return damaged(fmt::format("its loaded segment {} holds {} bytes of the file in {} bytes of memory", i,
                                 p.p_filesz, p.p_memsz));
    if (p.p_type == PT_DYNAMIC) dynamic = &p;
  }
  if (!dynamic) return std::nullopt;  // dlopen: "no dynamic section"

  // The dynamic section, and every table it points the dynamic loader at,
  // must lie in memory the loaded segments map: the loader reads them
  // before it can say anything (a wrong program header offset, for one,
  // leaves the symbol tables unmapped).
  const auto mapped = [&](std::uint64_t address, std::uint64_t length) {
    for (const Elf64_Phdr& p : headers)
      if (p.p_type == PT_LOAD && address >= p.p_vaddr && end_of(address, length) <= end_of(p.p_vaddr, p.p_memsz))
        return true;
    return false;
  };
  if (!mapped(dynamic->p_vaddr, dynamic->p_filesz))
    return damaged("its dynamic section lies outside the memory its segments map");
  std::vector<Elf64_Dyn> entries(dynamic->p_filesz / sizeof(Elf64_Dyn));
  in.seekg(static_cast<std::streamoff>(dynamic->p_offset));
  if (!in.read(reinterpret_cast<char*>(entries.data()), static_cast<std::streamsize>(entries.size() * sizeof(Elf64_Dyn))))
    return cut_short("dynamic section", end_of(dynamic->p_offset, dynamic->p_filesz));
  for (const Elf64_Dyn& d : entries) {
    if (d.d_tag == DT_NULL) break;
    switch (d.d_tag) {
      case DT_HASH: case DT_GNU_HASH: case DT_STRTAB: case DT_SYMTAB: case DT_RELA: case DT_REL:
      case DT_JMPREL: case DT_INIT: case DT_FINI: case DT_INIT_ARRAY: case DT_FINI_ARRAY: case DT_PLTGOT:
      case DT_VERSYM: case DT_VERDEF: case DT_VERNEED:
        if (!mapped(d.d_un.d_ptr, 1))
          return damaged(fmt::format("its dynamic section points at address {:#x} (tag {}), which its segments "
                                     "do not map", d.d_un.d_ptr, d.d_tag));
        break;
      default: break;
    }
  }
  return std::nullopt;
}

}  // namespace kitewake
