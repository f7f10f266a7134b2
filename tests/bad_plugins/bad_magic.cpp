// The entry symbol exists but returns no valid handshake.
#include "kitewake/plugin/registration.hpp"

extern "C" __attribute__((visibility("default"))) const kitewake::kitewake_plugin_entry*
kitewake_plugin_entry_v1() {
  static kitewake::kitewake_plugin_entry entry{};
  return &entry;
}
