// A plugin built for another framework ABI: the entry symbol and the magic are
// right, the ABI number is not. The loader must refuse it before reading
// anything else.
#include "kitewake/plugin/registration.hpp"

extern "C" __attribute__((visibility("default"))) const kitewake::kitewake_plugin_entry*
kitewake_plugin_entry_v1() {
  static kitewake::kitewake_plugin_entry entry{kitewake::local_handshake("99.0.0"), nullptr};
  entry.handshake.abi_version = 999;
  return &entry;
}
