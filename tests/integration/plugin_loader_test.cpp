// The loader's refusals, each with a deliberately broken plugin from
// tests/bad_plugins, asserted on the message; and the lifetime guarantee.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <elf.h>
#include <unistd.h>

#include <algorithm>
#include <cstring>
#include <fstream>
#include <functional>

#include "kitewake/commands/command_table.hpp"
#include "kitewake/interfaces/convection_law.hpp"
#include "kitewake/config/yaml_config.hpp"
#include "kitewake/plugin/registry.hpp"
#include "test_paths.hpp"

using ::testing::HasSubstr;
using ::testing::MatchesRegex;
using namespace kitewake;
namespace fs = std::filesystem;

namespace {
fs::path bad(const std::string& name) { return fs::path(test_paths::bad_plugins) / name; }

// The loader skips a library it cannot use and records why (one bad file
// must not stop the others); the first such reason.
std::string discover_error(const std::vector<fs::path>& dirs) {
  PluginRegistry r;
  r.discover(dirs);
  return r.failures().empty() ? "(no error)" : r.failures().front().message;
}

fs::path builtin_dir() { return plugin_search_path().back(); }
}  // namespace

TEST(PluginLoader, FileNotFoundListsThePathsTried) {
  PluginRegistry r;
  try {
    r.load_library("kitewake_nothing.so", {"/tmp/a", "/tmp/b"});
    FAIL() << "no error";
  } catch (const PluginError& e) {
    EXPECT_STREQ(e.what(),
                 "plugin library 'kitewake_nothing.so' not found; tried: /tmp/a/kitewake_nothing.so, "
                 "/tmp/b/kitewake_nothing.so");
  }
}

TEST(PluginLoader, NotAKitewakePlugin) {
  EXPECT_EQ(discover_error({bad("not_a_plugin")}),
            "plugin library " + (bad("not_a_plugin") / "kitewake_not_a_plugin.so").string() +
                ": not a kitewake plugin (no entry symbol 'kitewake_plugin_entry_v1')");
}

TEST(PluginLoader, NotASharedObjectAtAll) {
  const std::string e = discover_error({bad("not_elf")});
  EXPECT_THAT(e, HasSubstr("plugin library " + (bad("not_elf") / "kitewake_not_elf.so").string() + ": "));
  EXPECT_THAT(e, ::testing::AnyOf(HasSubstr("invalid ELF header"), HasSubstr("file too short")));
}

namespace {
// A copy of a real plugin, changed by `edit`, alone in a directory of its own:
// what the loader says of it.
std::string copy_refusal(const std::string& name, const std::function<void(std::string&)>& edit,
                         fs::path* copy_out = nullptr) {
  const fs::path dir = fs::temp_directory_path() / ("kitewake_" + name + "_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path copy = dir / ("kitewake_" + name + ".so");
  std::ifstream in(builtin_dir() / "kitewake_convection.so", std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  edit(bytes);
  std::ofstream(copy, std::ios::binary) << bytes;
  const std::string e = discover_error({dir});
  fs::remove_all(dir);
  if (copy_out) *copy_out = copy;
  return e;
}
}  // namespace

// A real plugin cut short (an interrupted copy): dlopen would map segments
// past the end of the file and fault (SIGBUS, the whole process) on touching
// them; the loader measures the segments against the file first.
TEST(PluginLoader, ACutShortCopyOfARealPluginIsRefusedWithItsSize) {
  fs::path copy;
  // Cut inside what the loaded segments map (debug information may make up
  // the file's second half).
  const std::string e = copy_refusal("cut_short", [](std::string& b) {
    Elf64_Ehdr h;
    std::memcpy(&h, b.data(), sizeof h);
    std::uint64_t loaded_end = 0;
    for (int i = 0; i < h.e_phnum; ++i) {
      Elf64_Phdr p;
      std::memcpy(&p, b.data() + h.e_phoff + i * sizeof p, sizeof p);
      if (p.p_type == PT_LOAD) loaded_end = std::max<std::uint64_t>(loaded_end, p.p_offset + p.p_filesz);
    }
    b.resize(loaded_end / 2);
  }, &copy);
  EXPECT_THAT(e, MatchesRegex("plugin library " + copy.string() +
                              ": damaged or cut short: its loaded segment [0-9]+ ends at byte [0-9]+, the file has "
                              "[0-9]+ bytes \\(copy or build it again\\)"));
}

// The program header table's offset moved by three entries (the fuzzer's
// finding): the table read there maps the writable segment but not the
// symbol tables, and dlopen faulted reading them.
TEST(PluginLoader, ACopyWhoseSymbolTablesAreNotMappedIsRefused) {
  const std::string e = copy_refusal("moved_headers", [](std::string& b) {
    Elf64_Ehdr h;
    std::memcpy(&h, b.data(), sizeof h);
    h.e_phoff += 3 * sizeof(Elf64_Phdr);
    std::memcpy(b.data(), &h, sizeof h);
  });
  EXPECT_THAT(e, HasSubstr(": damaged: its dynamic section points at address "));
  EXPECT_THAT(e, HasSubstr("which its segments do not map (copy or build it again)"));
}

TEST(PluginLoader, AbiMismatchNamesBothVersions) {
  EXPECT_THAT(discover_error({bad("abi_mismatch")}),
              HasSubstr("kitewake_bad_abi_mismatch.so: ABI mismatch: plugin built for kitewake ABI 999, "
                        "this kitewake " KITEWAKE_VERSION_STRING " has ABI " + std::to_string(kAbiVersion) + "; rebuild the plugin"));
}

TEST(PluginLoader, EntryWithoutHandshakeIsNotAPlugin) {
  EXPECT_THAT(discover_error({bad("bad_magic")}),
              HasSubstr("kitewake_bad_bad_magic.so: not a kitewake plugin (entry symbol "
                        "'kitewake_plugin_entry_v1' has no valid handshake)"));
}

TEST(PluginLoader, StringAbiMismatchIsReportedAsAnAbiMismatch) {
  // Built with _GLIBCXX_USE_CXX11_ABI=0: dlopen fails on an undefined symbol
  // before the handshake can be read; the message says why.
  EXPECT_THAT(discover_error({bad("string_abi_mismatch")}),
              MatchesRegex(".*kitewake_bad_string_abi_mismatch.so: ABI mismatch: the plugin was built with the other "
                           "libstdc\\+\\+ string ABI \\(_GLIBCXX_USE_CXX11_ABI=0, this kitewake uses 1\\): undefined "
                           "symbol _ZNK8kitewake10Parameters8get_realERKSs; rebuild.*"));
}

TEST(PluginLoader, ABadLibraryIsSkippedAndTheOthersLoad) {
  // One unusable file on the path does not stop the built-in plugins; a
  // config asking for a plugin that is not there names the failed library.
  PluginRegistry r;
  r.discover({bad("abi_mismatch"), builtin_dir()});
  ASSERT_EQ(r.failures().size(), 1u);
  EXPECT_FALSE(r.of_kind(ComponentKind::convection).empty());
  ComponentConfig c;
  c.type = "abi_plugin";
  c.slot = "convection";
  c.location = {"case.yaml", 3, 13};
  try {
    r.create(c, ComponentKind::convection);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("case.yaml:3:13: convection: no convection plugin named 'abi_plugin'"));
    EXPECT_THAT(e.what(), HasSubstr("(plugin libraries that could not be loaded: plugin library " +
                                    (bad("abi_mismatch") / "kitewake_bad_abi_mismatch.so").string() +
                                    ": ABI mismatch"));
  }
}

TEST(PluginLoader, StructLayoutMismatchIsCaughtByTheHandshake) {
  // Every other field agrees; the sizes of the structs passed to plugins do not.
  EXPECT_THAT(discover_error({bad("layout_mismatch")}),
              MatchesRegex(".*kitewake_bad_layout_mismatch.so: ABI mismatch \\(the layout of the structs passed to "
                           "plugins \\(signature: plugin [0-9a-f]{16}, kitewake [0-9a-f]{16}.*"));
}

TEST(PluginLoader, EigenAlignmentMismatchIsCaughtByTheHandshake) {
  EXPECT_THAT(discover_error({bad("eigen_align_mismatch")}),
              MatchesRegex(".*kitewake_bad_eigen_align_mismatch.so: ABI mismatch \\(EIGEN_MAX_ALIGN_BYTES: "
                           "plugin 0, kitewake [0-9]+\\); rebuild.*"));
}

TEST(PluginLoader, DuplicateNameNamesBothFiles) {
  EXPECT_EQ(discover_error({builtin_dir(), bad("duplicate_name")}),
            "duplicate plugin name 'free': registered by " +
                (builtin_dir() / "kitewake_convection.so").string() + " and by " +
                (bad("duplicate_name") / "kitewake_bad_duplicate_name.so").string());
}

TEST(PluginLoader, ThrowingConstructorIsAnInputErrorWithTheReason) {
  PluginRegistry r;
  r.discover({bad("throwing_constructor")});
  ComponentConfig c;
  c.type = "throwing";
  c.slot = "convection";
  c.location = {"case.yaml", 4, 3};
  c.parameters = std::make_shared<Parameters>();
  try {
    r.create(c, ComponentKind::convection);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "case.yaml:4:3: convection: plugin 'throwing' (" +
                  (bad("throwing_constructor") / "kitewake_bad_throwing_constructor.so").string() +
                  ") failed to construct: deliberate failure in the constructor");
  }
}

TEST(PluginLoader, WrongKindForTheSlot) {
  PluginRegistry r;
  r.discover({builtin_dir()});
  ComponentConfig c;
  c.type = "free";
  c.slot = "wake";
  c.location = {"case.yaml", 2, 7};
  EXPECT_THROW(
      {
        try {
          r.create(c, ComponentKind::wake);
        } catch (const InputError& e) {
          EXPECT_THAT(e.what(), HasSubstr("case.yaml:2:7: wake: 'free' is a convection plugin ("));
          EXPECT_THAT(e.what(), HasSubstr("), but this slot needs a wake plugin"));
          throw;
        }
      },
      InputError);
}

TEST(PluginLoader, ObjectsKeepTheirLibraryLoaded) {
  std::shared_ptr<ConvectionLaw> law;
  {
    PluginRegistry r;
    r.discover({builtin_dir()});
    ComponentConfig c;
    c.type = "far";
    c.slot = "convection";
    c.parameters = std::make_shared<Parameters>(
        example_parameters_with(r.find("far")->descriptor.spec, r, {}, "(far defaults)"));
    law = std::dynamic_pointer_cast<ConvectionLaw>(r.create(c, ComponentKind::convection));
  }  // the registry and its handles are gone; the object's deleter holds the library
  ASSERT_TRUE(law);
  ConvectionInput<double> in;
  in.wind = {12, 0, 0};
  in.induced = {-2, 0.5, 0};
  const Vec3<double> v = law->convection_velocity(in);  // paper B Eq. 32: u_inf + u_i
  EXPECT_EQ(v.x, 10);
  EXPECT_EQ(v.y, 0.5);
  EXPECT_EQ(law->identity().name, "far");
}

TEST(PluginLoader, EarlierDirectoryShadowsALibraryOfTheSameFileName) {
  // A copy of the convection library in a second, distinct directory listed
  // first: its plugins are loaded from there, once (no duplicate-name error),
  // and the built-in file of the same name is not opened.
  const fs::path other = fs::temp_directory_path() / ("kitewake_shadow_" + std::to_string(::getpid()));
  fs::create_directories(other);
  fs::copy_file(builtin_dir() / "kitewake_convection.so", other / "kitewake_convection.so",
                fs::copy_options::overwrite_existing);
  ASSERT_NE(fs::canonical(other), fs::canonical(builtin_dir()));
  PluginRegistry r;
  EXPECT_NO_THROW(r.discover({other, builtin_dir()}));
  const auto conv = r.of_kind(ComponentKind::convection);
  ASSERT_EQ(conv.size(), 3u);
  for (const auto* rec : conv) EXPECT_EQ(fs::canonical(rec->file.parent_path()), fs::canonical(other)) << rec->descriptor.name;
  // ... and the shadowing is a warning naming both files.
  ASSERT_EQ(r.warnings().size(), 1u);
  EXPECT_EQ(r.warnings()[0], "plugin library " + (other / "kitewake_convection.so").string() + " shadows " +
                                 (builtin_dir() / "kitewake_convection.so").string() +
                                 " (same file name; the first is used)");
  // The other kinds still come from the built-in directory.
  EXPECT_FALSE(r.of_kind(ComponentKind::wake).empty());
  fs::remove_all(other);
}
