// Fuzz target: a plugin library's handshake, two ways.
// - A copy of a real plugin (the convection plugin, built without coverage
//   counters so that it may be loaded and unloaded), cut short at any length
//   and with any bytes of its ELF header changed: the loader loads it or
//   refuses it with a PluginError that names the file. (The program headers
//   and what follows them say where code and data land and are run on
//   trust: a segment's type changed from "load" leaves a valid library with
//   its constants missing, and no loader can tell. The input reaches them
//   only by cutting the file short.)
// - A plugin whose handshake fields are the input's (each field this build's
//   own XOR the input's bytes): it loads exactly when every field the loader
//   compares is this build's, and a refusal names the file; an independent
//   statement of what the handshake promises.
#include <dlfcn.h>
#include <elf.h>
#include <fuzzer/FuzzedDataProvider.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string>

#include "fuzz_support.hpp"
#include "kitewake/core/error.hpp"
#include "kitewake/plugin/registry.hpp"
#include "kitewake/version.hpp"

namespace fs = std::filesystem;

namespace {

const std::string& image() {
  static const std::string bytes = [] {
    std::ifstream in(KITEWAKE_FUZZ_PLUGIN_IMAGE, std::ios::binary);
    std::string b((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (b.size() < 4096) {
      std::fprintf(stderr, "fuzz_plugin: no plugin image at %s\n", KITEWAKE_FUZZ_PLUGIN_IMAGE);
      std::abort();
    }
    return b;
  }();
  return bytes;
}

kitewake::kitewake_abi_handshake* handshake_slot() {
  static kitewake::kitewake_abi_handshake* slot = [] {
    void* h = dlopen(KITEWAKE_FUZZ_HANDSHAKE_PLUGIN, RTLD_NOW | RTLD_NODELETE);
    void* f = h ? dlsym(h, "kitewake_fuzz_handshake") : nullptr;
    if (!f) {
      std::fprintf(stderr, "fuzz_plugin: no handshake plugin at %s\n", KITEWAKE_FUZZ_HANDSHAKE_PLUGIN);
      std::abort();
    }
    return reinterpret_cast<kitewake::kitewake_abi_handshake* (*)()>(f)();
  }();
  return slot;
}

// Loads `file` into a registry of its own; aborts unless it loads or the
// refusal names the file. Whether it loaded.
bool loads(const fs::path& file) {
  kitewake::PluginRegistry registry;
  try {
    registry.load_library(file, {});
    return true;
  } catch (const kitewake::PluginError& e) {
    const std::string message = e.what();
    if (message.rfind("plugin library " + file.string() + ": ", 0) != 0) {
      std::fprintf(stderr, "A plugin refusal that does not name its file:\n%s\n", message.c_str());
      std::abort();
    }
    return false;
  }
}

void corrupted_copy(FuzzedDataProvider& in) {
  std::string bytes = image();
  const std::size_t header_size = sizeof(Elf64_Ehdr);
  const std::size_t cut = in.ConsumeBool() ? in.ConsumeIntegralInRange<std::size_t>(0, bytes.size()) : bytes.size();
  while (in.remaining_bytes() >= 3) {
    const std::size_t at = in.ConsumeIntegralInRange<std::size_t>(0, header_size - 1);
    bytes[at] = static_cast<char>(in.ConsumeIntegral<std::uint8_t>());
  }
  bytes.resize(cut);
  // A new name for every input: the dynamic loader knows a library by name,
  // and would hand back an earlier copy still loaded.
  static unsigned serial = 0;
  const fs::path file =
      kitewake::fuzz::write_scratch("kitewake_copy_" + std::to_string(serial++) + ".so", bytes);
  loads(file);
  fs::remove(file);
}

void fuzzed_handshake(FuzzedDataProvider& in) {
  const kitewake::kitewake_abi_handshake ours = kitewake::local_handshake(KITEWAKE_VERSION_STRING);
  kitewake::kitewake_abi_handshake theirs = ours;
  bool differs = false;
  auto field = [&](std::uint32_t& f) {
    const auto mask = in.ConsumeIntegral<std::uint32_t>();
    f ^= mask;
    differs = differs || mask != 0;
  };
  for (std::uint32_t* f : {&theirs.magic, &theirs.handshake_size, &theirs.abi_version, &theirs.gxx_abi_version,
                           &theirs.cxx11_string_abi, &theirs.eigen_version, &theirs.eigen_max_align_bytes,
                           &theirs.dual_directions, &theirs.sizeof_dual1, &theirs.sizeof_dual2,
                           &theirs.sizeof_adjoint1, &theirs.sizeof_std_string, &theirs.sizeof_parameters})
    field(*f);
  const auto signature_mask = in.ConsumeIntegral<std::uint64_t>();
  theirs.layout_signature ^= signature_mask;
  differs = differs || signature_mask != 0;
  // The version string is informational: any text, never compared.
  static std::string version;
  version = in.ConsumeRemainingBytesAsString();
  theirs.kitewake_version = version.c_str();
  *handshake_slot() = theirs;
  if (loads(KITEWAKE_FUZZ_HANDSHAKE_PLUGIN) == differs) {
    std::fprintf(stderr, "A handshake %s\n", differs ? "that differs from this build's was accepted"
                                                     : "equal to this build's was refused");
    std::abort();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FuzzedDataProvider in(data, size);
  if (in.ConsumeBool())
    corrupted_copy(in);
  else
    fuzzed_handshake(in);
  return 0;
}
