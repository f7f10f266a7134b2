#pragma once
// Plugin discovery, loading and creation. The registry opens plugin libraries
// with Boost.DLL, checks each one's ABI handshake before anything else,
// records the plugins it registers and creates components from validated
// configs. Every object it hands out is a shared_ptr whose deleter holds the
// library, so no object can outlive its code.

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "kitewake/core/error.hpp"
#include "kitewake/core/export.hpp"
#include "kitewake/plugin/registration.hpp"

namespace boost::dll {
class shared_library;
}

namespace kitewake {

struct PluginRecord {
  // Declared first so it is destroyed last: the descriptor's factory is code
  // in this library.
  std::shared_ptr<boost::dll::shared_library> library;
  PluginDescriptor descriptor;  // a copy; its factory's code lives in `library`
  std::filesystem::path file;
};

// Where plugin libraries are looked for, in order of precedence:
//  1. the config's `plugin_path` (relative entries against the config's folder),
//  2. the environment variable KITEWAKE_PLUGIN_PATH (':'-separated),
//  3. <dir of libkitewake.so>/kitewake/plugins: the build tree when run from it,
//     the install prefix when installed.
// A library file name found in an earlier directory shadows the same name later.
KITEWAKE_API std::vector<std::filesystem::path> plugin_search_path(
    const std::vector<std::filesystem::path>& config_dirs = {});

class KITEWAKE_API PluginRegistry {
 public:
  PluginRegistry();
  ~PluginRegistry();
  PluginRegistry(const PluginRegistry&) = delete;
  PluginRegistry& operator=(const PluginRegistry&) = delete;

  // Loads every kitewake_*.so in the directories (see plugin_search_path).
  // Missing directories are skipped. A library that cannot be used (not a
  // plugin, ABI mismatch, duplicate name, ...) is skipped and recorded in
  // failures(): one bad file does not stop the others, and a command that
  // asks for a plugin it cannot find names the failed libraries. A file
  // name that an earlier directory already had is not loaded (shadowed) and
  // recorded in warnings(), naming both files.
  void discover(const std::vector<std::filesystem::path>& dirs);
  struct LoadFailure {
    std::filesystem::path file;
    std::string message;  // the one-line reason, naming the file
  };
  const std::vector<LoadFailure>& failures() const { return failures_; }
  const std::vector<std::string>& warnings() const { return warnings_; }
  // Loads one library. A relative or bare name is looked for in `dirs`;
  // not found: a PluginError listing the paths tried.
  void load_library(const std::filesystem::path& file,
                    const std::vector<std::filesystem::path>& dirs = {});

  const std::vector<std::filesystem::path>& searched() const { return searched_; }
  const std::vector<PluginRecord>& records() const { return records_; }
  const PluginRecord* find(std::string_view name) const;
  std::vector<const PluginRecord*> of_kind(ComponentKind kind) const;
  // The registered name closest to `name` among those of `kind`, or empty.
  std::string suggest(std::string_view name, std::optional<ComponentKind> kind = {}) const;

  // Creates a component from a validated config; `expected` is the kind the
  // slot needs. Wrong kind or a throwing constructor: InputError naming the
  // config location, the plugin and its file.
  std::shared_ptr<Component> create(const ComponentConfig& config, ComponentKind expected) const;

  // The same, as a given interface (e.g. ElementWakeModel); a plugin of the
  // right kind but another face is an InputError too.
  template <class Interface>
  std::shared_ptr<Interface> create_as(const ComponentConfig& config, ComponentKind expected,
                                       std::string_view interface_name) const {
    auto c = create(config, expected);
    auto typed = std::dynamic_pointer_cast<Interface>(c);
    if (!typed) wrong_interface(config, interface_name);
    return typed;
  }

  // " (plugin libraries that could not be loaded: ...)" or empty: appended
  // to a "no plugin named" error, since the plugin may be in one of them.
  std::string failures_text() const;

 private:
  [[noreturn]] void wrong_interface(const ComponentConfig& config,
                                    std::string_view interface_name) const;
  void add_library(const std::filesystem::path& file);

  std::vector<PluginRecord> records_;
  std::vector<std::filesystem::path> loaded_files_;
  std::vector<std::filesystem::path> searched_;
  std::vector<LoadFailure> failures_;
  std::vector<std::string> warnings_;
};

}  // namespace kitewake
