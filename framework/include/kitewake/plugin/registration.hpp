#pragma once
// What a plugin library writes to register its plugins: one entry per plugin,
//
//   KITEWAKE_PLUGIN_LIBRARY(registrar) {
//     registrar.add<MyWake>("my_wake", "1.0.0", "One-line summary");
//   }
//
// where MyWake derives from one of the interfaces (through its CRTP helper),
// has a constructor MyWake(const kitewake::Parameters&) and a static
// `kitewake::ParameterSpec parameters()`. The macro defines the library's one
// exported extern "C" entry, which carries the ABI handshake.

#include <functional>
#include <memory>
#include <string>
#include <type_traits>
#include <vector>

#include "kitewake/interfaces/convection_law.hpp"
#include "kitewake/interfaces/kite_dynamics.hpp"
#include "kitewake/interfaces/nlp_backend.hpp"
#include "kitewake/interfaces/wake_model.hpp"
#include "kitewake/params/parameter_spec.hpp"
#include "kitewake/plugin/abi.hpp"
#include "kitewake/version.hpp"

namespace kitewake {

template <class T>
constexpr ComponentKind kind_of() {
  if constexpr (std::is_base_of_v<KiteDynamics, T>) return ComponentKind::dynamics;
  else if constexpr (std::is_base_of_v<WakeModel, T>) return ComponentKind::wake;
  else if constexpr (std::is_base_of_v<ConvectionLaw, T>) return ComponentKind::convection;
  else {
    static_assert(std::is_base_of_v<NlpBackend, T>,
                  "a plugin must derive from KiteDynamics, WakeModel, ConvectionLaw or NlpBackend");
    return ComponentKind::solver;
  }
}

template <class T>
std::string interface_of() {
  if constexpr (std::is_base_of_v<ElementWakeModel, T>) return to_string(WakeFace::element);
  else if constexpr (std::is_base_of_v<SteadyWakeModel, T>) return to_string(WakeFace::steady);
  else return {};
}

class PluginRegistrar {
 public:
  template <class T>
  void add(std::string name, std::string version, std::string summary) {
    static_assert(std::is_constructible_v<T, const Parameters&>,
                  "a plugin needs a constructor T(const kitewake::Parameters&)");
    plugins_.push_back(PluginDescriptor{
        kind_of<T>(), std::move(name), std::move(version), std::move(summary), T::parameters(),
        [](const Parameters& p) -> std::unique_ptr<Component> { return std::make_unique<T>(p); },
        interface_of<T>()});
  }
  const std::vector<PluginDescriptor>& plugins() const { return plugins_; }

 private:
  std::vector<PluginDescriptor> plugins_;
};

extern "C" {
// What the entry symbol returns. The handshake comes first and is read alone
// until it has been checked.
struct kitewake_plugin_entry {
  kitewake_abi_handshake handshake;
  const std::vector<PluginDescriptor>* (*plugins)();
};
}

using PluginEntryFunction = const kitewake_plugin_entry*();

}  // namespace kitewake

#define KITEWAKE_PLUGIN_LIBRARY(registrar)                                                  \
  static void kitewake_register_plugins_(::kitewake::PluginRegistrar& registrar);          \
  static const std::vector<::kitewake::PluginDescriptor>* kitewake_plugin_list_() {        \
    static const ::kitewake::PluginRegistrar r = [] {                                       \
      ::kitewake::PluginRegistrar reg;                                                       \
      kitewake_register_plugins_(reg);                                                       \
      return reg;                                                                            \
    }();                                                                                     \
    return &r.plugins();                                                                     \
  }                                                                                          \
  extern "C" __attribute__((visibility("default"))) const ::kitewake::kitewake_plugin_entry* \
  kitewake_plugin_entry_v1() {                                                               \
    static const ::kitewake::kitewake_plugin_entry entry{                                   \
        ::kitewake::local_handshake(KITEWAKE_VERSION_STRING), &kitewake_plugin_list_};      \
    return &entry;                                                                           \
  }                                                                                          \
  static void kitewake_register_plugins_(::kitewake::PluginRegistrar& registrar)
