#include "kitewake/plugin/registry.hpp"

#include <dlfcn.h>
#include <fmt/format.h>

#include <algorithm>
#include <boost/dll/runtime_symbol_info.hpp>
#include <boost/dll/shared_library.hpp>
#include <cstdlib>
#include <map>
#include <set>

#include "kitewake/core/text.hpp"
#include "elf_image_check.hpp"
#include "kitewake/version.hpp"

namespace fs = std::filesystem;

namespace kitewake {

namespace {

bool is_plugin_file_name(const fs::path& p) {
  const std::string name = p.filename().string();
  return name.rfind("kitewake_", 0) == 0 && p.extension() == ".so";
}

// The reason dlopen gives for a library that Boost.DLL could not open. A
// plugin compiled with the other libstdc++ string ABI does not get as far as
// its handshake: it needs the framework's std::string functions under the
// other ABI's names (old: std::string is "Ss"; new: "__cxx11"), so say that.
std::string dlopen_reason(const fs::path& file) {
  void* h = ::dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (h) {
    ::dlclose(h);
    return "cannot be loaded";
  }
  const char* e = ::dlerror();
  const std::string reason = e ? e : "cannot be loaded";
  const auto at = reason.find("undefined symbol: ");
  if (at != std::string::npos) {
    const std::string symbol = reason.substr(at + 18);
    const bool ours_new = _GLIBCXX_USE_CXX11_ABI != 0;
    const bool other = ours_new ? symbol.find("Ss") != std::string::npos : symbol.find("__cxx11") != std::string::npos;
    if (other && symbol.rfind("_ZN", 0) == 0 && symbol.find("kitewake") != std::string::npos)
      return fmt::format("ABI mismatch: the plugin was built with the other libstdc++ string ABI "
                         "(_GLIBCXX_USE_CXX11_ABI={}, this kitewake uses {}): undefined symbol {}; rebuild it "
                         "without changing _GLIBCXX_USE_CXX11_ABI",
                         ours_new ? 0 : 1, ours_new ? 1 : 0, symbol);
  }
  return reason;
}

std::string eigen_text(std::uint32_t v) {
  return fmt::format("{}.{}.{}", v / 10000, (v / 100) % 100, v % 100);
}

// Every field of the handshake that differs from ours, as "what: plugin X, kitewake Y".
std::vector<std::string> handshake_mismatches(const kitewake_abi_handshake& p,
                                              const kitewake_abi_handshake& h) {
  std::vector<std::string> out;
  auto cmp = [&](const char* what, std::uint32_t a, std::uint32_t b) {
    if (a != b) out.push_back(fmt::format("{}: plugin {}, kitewake {}", what, a, b));
  };
  cmp("g++ C++ ABI (__GXX_ABI_VERSION)", p.gxx_abi_version, h.gxx_abi_version);
  cmp("libstdc++ string ABI (_GLIBCXX_USE_CXX11_ABI)", p.cxx11_string_abi, h.cxx11_string_abi);
  if (p.eigen_version != h.eigen_version)
    out.push_back("Eigen version: plugin " + eigen_text(p.eigen_version) + ", kitewake " +
                  eigen_text(h.eigen_version));
  cmp("EIGEN_MAX_ALIGN_BYTES", p.eigen_max_align_bytes, h.eigen_max_align_bytes);
  cmp("AD directions", p.dual_directions, h.dual_directions);
  cmp("sizeof(Dual1)", p.sizeof_dual1, h.sizeof_dual1);
  cmp("sizeof(Dual2)", p.sizeof_dual2, h.sizeof_dual2);
  cmp("sizeof(Adjoint1)", p.sizeof_adjoint1, h.sizeof_adjoint1);
  cmp("sizeof(std::string)", p.sizeof_std_string, h.sizeof_std_string);
  cmp("sizeof(kitewake::Parameters)", p.sizeof_parameters, h.sizeof_parameters);
  if (out.empty() && p.layout_signature != h.layout_signature)
    out.push_back(fmt::format("the layout of the structs passed to plugins (signature: plugin {:016x}, kitewake "
                              "{:016x}; built against other kitewake headers)",
                              p.layout_signature, h.layout_signature));
  return out;
}

}  // namespace

std::vector<fs::path> plugin_search_path(const std::vector<fs::path>& config_dirs) {
  std::vector<fs::path> dirs(config_dirs.begin(), config_dirs.end());
  if (const char* env = std::getenv("KITEWAKE_PLUGIN_PATH")) {
    std::string s = env;
    std::size_t start = 0;
    while (start <= s.size()) {
      const std::size_t end = std::min(s.find(':', start), s.size());
      if (end > start) dirs.emplace_back(s.substr(start, end - start));
      start = end + 1;
    }
  }
  boost::dll::fs::error_code ec;
  const fs::path self = boost::dll::this_line_location(ec);
  if (!ec) dirs.push_back(self.parent_path() / "kitewake" / "plugins");
  // Deduplicate, keeping the first occurrence (precedence).
  std::vector<fs::path> out;
  for (auto& d : dirs) {
    const fs::path n = d.lexically_normal();
    if (std::find(out.begin(), out.end(), n) == out.end()) out.push_back(n);
  }
  return out;
}

PluginRegistry::PluginRegistry() = default;
PluginRegistry::~PluginRegistry() = default;

void PluginRegistry::discover(const std::vector<fs::path>& dirs) {
  std::map<std::string, fs::path> seen;  // file names: earlier directories shadow later ones
  for (const auto& dir : dirs) {
    searched_.push_back(dir);
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) continue;
    std::vector<fs::path> files;
    for (const auto& entry : fs::directory_iterator(dir, ec))
      if (is_plugin_file_name(entry.path())) files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    for (const auto& f : files) {
      const auto [it, fresh] = seen.emplace(f.filename().string(), f);
      if (!fresh) {
        if (fs::weakly_canonical(it->second) != fs::weakly_canonical(f))
          warnings_.push_back(fmt::format("plugin library {} shadows {} (same file name; the first is used)",
                                          it->second.string(), f.string()));
        continue;
      }
      try {
        add_library(f);
      } catch (const PluginError& e) {
        failures_.push_back({f, e.what()});
      }
    }
  }
}

void PluginRegistry::load_library(const fs::path& file, const std::vector<fs::path>& dirs) {
  std::vector<fs::path> tried;
  auto try_path = [&](const fs::path& p) {
    tried.push_back(p);
    std::error_code ec;
    return fs::is_regular_file(p, ec);
  };
  if (file.is_absolute() || file.has_parent_path()) {
    if (try_path(file)) return add_library(fs::absolute(file));
  } else {
    for (const auto& d : dirs)
      if (try_path(d / file)) return add_library(fs::absolute(d / file));
  }
  std::vector<std::string> t;
  for (const auto& p : tried) t.push_back(p.string());
  throw PluginError(fmt::format("plugin library '{}' not found; tried: {}", file.string(),
                                t.empty() ? std::string("(no directories)") : join(t)));
}

void PluginRegistry::add_library(const fs::path& file_in) {
  const fs::path file = fs::weakly_canonical(file_in);
  if (std::find(loaded_files_.begin(), loaded_files_.end(), file) != loaded_files_.end()) return;

  if (const auto refusal = elf_image_refusal(file))
    throw PluginError(fmt::format("plugin library {}: {}", file.string(), *refusal));
  auto lib = std::make_shared<boost::dll::shared_library>();
  boost::dll::fs::error_code ec;
  lib->load(file, boost::dll::load_mode::rtld_now | boost::dll::load_mode::rtld_local, ec);
  if (ec) throw PluginError(fmt::format("plugin library {}: {}", file.string(), dlopen_reason(file)));
  if (!lib->has(kEntrySymbol))
    throw PluginError(fmt::format("plugin library {}: not a kitewake plugin (no entry symbol '{}')",
                                  file.string(), kEntrySymbol));

  const kitewake_plugin_entry* entry = lib->get<PluginEntryFunction>(kEntrySymbol)();
  const kitewake_abi_handshake ours = local_handshake(KITEWAKE_VERSION_STRING);
  if (!entry || entry->handshake.magic != kHandshakeMagic)
    throw PluginError(fmt::format("plugin library {}: not a kitewake plugin (entry symbol '{}' "
                                  "has no valid handshake)", file.string(), kEntrySymbol));
  const auto& theirs = entry->handshake;
  if (theirs.abi_version != ours.abi_version)
    throw PluginError(fmt::format(
        "plugin library {}: ABI mismatch: plugin built for kitewake ABI {}, this kitewake {} has "
        "ABI {}; rebuild the plugin against this kitewake",
        file.string(), theirs.abi_version, KITEWAKE_VERSION_STRING, ours.abi_version));
  if (theirs.handshake_size != ours.handshake_size)
    throw PluginError(fmt::format(
        "plugin library {}: ABI mismatch: its handshake has {} bytes, this kitewake {}'s {} (built against "
        "other kitewake headers of the same ABI number); rebuild the plugin against this kitewake",
        file.string(), theirs.handshake_size, KITEWAKE_VERSION_STRING, ours.handshake_size));
  if (auto diffs = handshake_mismatches(theirs, ours); !diffs.empty())
    throw PluginError(fmt::format("plugin library {}: ABI mismatch ({}); rebuild the plugin with "
                                  "this kitewake's headers, compiler and Eigen",
                                  file.string(), join(diffs, "; ")));

  const std::vector<PluginDescriptor>* list = entry->plugins();
  for (const auto& d : *list) {
    if (const PluginRecord* other = find(d.name))
      throw PluginError(fmt::format("duplicate plugin name '{}': registered by {} and by {}", d.name,
                                    other->file.string(), file.string()));
  }
  // Names within one library must be unique too.
  std::set<std::string> names;
  for (const auto& d : *list)
    if (!names.insert(d.name).second)
      throw PluginError(fmt::format("duplicate plugin name '{}': registered twice by {}", d.name,
                                    file.string()));
  for (const auto& d : *list) records_.push_back(PluginRecord{lib, d, file});
  loaded_files_.push_back(file);
}

const PluginRecord* PluginRegistry::find(std::string_view name) const {
  for (const auto& r : records_)
    if (r.descriptor.name == name) return &r;
  return nullptr;
}

std::vector<const PluginRecord*> PluginRegistry::of_kind(ComponentKind kind) const {
  std::vector<const PluginRecord*> out;
  for (const auto& r : records_)
    if (r.descriptor.kind == kind) out.push_back(&r);
  return out;
}

std::string PluginRegistry::suggest(std::string_view name, std::optional<ComponentKind> kind) const {
  std::vector<std::string> names;
  for (const auto& r : records_)
    if (!kind || r.descriptor.kind == *kind) names.push_back(r.descriptor.name);
  return nearest(name, names);
}

std::shared_ptr<Component> PluginRegistry::create(const ComponentConfig& config,
                                                  ComponentKind expected) const {
  const std::string where = config.location.to_string() + ": " + config.slot;
  const PluginRecord* r = find(config.type);
  if (!r) {
    const std::string s = suggest(config.type, expected);
    throw InputError(fmt::format("{}: no {} plugin named '{}'{}{}", where, to_string(expected),
                                 config.type, s.empty() ? "" : "; did you mean '" + s + "'?",
                                 failures_text()));
  }
  if (r->descriptor.kind != expected)
    throw InputError(fmt::format("{}: '{}' is a {} plugin ({}), but this slot needs a {} plugin",
                                 where, config.type, to_string(r->descriptor.kind), r->file.string(),
                                 to_string(expected)));
  static const Parameters no_parameters;
  const Parameters& params = config.parameters ? *config.parameters : no_parameters;
  std::unique_ptr<Component> object;
  try {
    object = r->descriptor.factory(params);
  } catch (const std::exception& e) {
    throw InputError(fmt::format("{}: plugin '{}' ({}) failed to construct: {}", where, config.type,
                                 r->file.string(), e.what()));
  } catch (...) {
    throw InputError(fmt::format("{}: plugin '{}' ({}) failed to construct: unknown exception",
                                 where, config.type, r->file.string()));
  }
  if (!object)
    throw InputError(fmt::format("{}: plugin '{}' ({}) returned no object", where, config.type,
                                 r->file.string()));
  object->identity_ = ComponentIdentity{r->descriptor.name, r->descriptor.version, r->file.string()};
  // The deleter keeps the library loaded for as long as the object lives.
  auto lib = r->library;
  return std::shared_ptr<Component>(object.release(), [lib](Component* c) { delete c; });
}

std::string PluginRegistry::failures_text() const {
  if (failures_.empty()) return "";
  std::vector<std::string> f;
  for (const auto& x : failures_) f.push_back(x.message);
  return " (plugin libraries that could not be loaded: " + join(f, "; ") + ")";
}

void PluginRegistry::wrong_interface(const ComponentConfig& config,
                                     std::string_view interface_name) const {
  throw InputError(fmt::format("{}: {}: plugin '{}' does not provide the {} interface this slot needs",
                               config.location.to_string(), config.slot, config.type,
                               interface_name));
}

}  // namespace kitewake
