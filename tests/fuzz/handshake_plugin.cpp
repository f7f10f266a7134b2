// A plugin library whose handshake the plugin fuzz target writes before each
// load: it starts as this build's own and the target overwrites it with the
// input's fields. It registers no plugins (a handshake that passes loads an
// empty library).
#include "kitewake/plugin/registration.hpp"
#include "kitewake/version.hpp"

namespace {
const std::vector<kitewake::PluginDescriptor>* no_plugins() {
  static const std::vector<kitewake::PluginDescriptor> none;
  return &none;
}
kitewake::kitewake_plugin_entry entry{kitewake::local_handshake(KITEWAKE_VERSION_STRING), &no_plugins};
}  // namespace

extern "C" __attribute__((visibility("default"))) const kitewake::kitewake_plugin_entry* kitewake_plugin_entry_v1() {
  return &entry;
}

// The handshake the next load reads.
extern "C" __attribute__((visibility("default"))) kitewake::kitewake_abi_handshake* kitewake_fuzz_handshake() {
  return &entry.handshake;
}
