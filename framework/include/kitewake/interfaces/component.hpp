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

}  // namespace kitewake
