#pragma once
// The common base of the four component interfaces.

#include <string>

#include "kitewake/core/export.hpp"
#include "kitewake/core/kind.hpp"

namespace kitewake {

class PluginRegistry;

// Who a component is: filled in by the registry when it creates the object.
struct ComponentIdentity {
  std::string name;     // registered plugin name, e.g. "vortex_dipole"
  std::string version;  // plugin version
  std::string library;  // path of the shared library it came from
};

class KITEWAKE_API Component {
 public:
  virtual ~Component();
  virtual ComponentKind kind() const = 0;
  const ComponentIdentity& identity() const { return identity_; }

 private:
  friend class PluginRegistry;
  ComponentIdentity identity_;
};

// "plugin 'NAME' (FILE), FUNCTION: WHAT", unless WHAT already names a plugin.
KITEWAKE_API std::string plugin_failure_text(const Component& c, const char* function, const char* what);
// Rethrows the exception being handled with the plugin, its file and the
// function in its message: an InputError stays an InputError (exit 2),
// anything else becomes a RunError (exit 1).
[[noreturn]] KITEWAKE_API void rethrow_naming_plugin(const Component& c, const char* function);

// Runs a plugin's function f() so that an exception leaving it names the
// plugin (the interfaces' CRTP helpers wrap every call into the plugin's
// templates with it; no cost unless something throws).
template <class F>
decltype(auto) call_plugin(const Component& c, const char* function, F&& f) {
  try {
    return f();
  } catch (...) {
    rethrow_naming_plugin(c, function);
  }
}

}  // namespace kitewake
