// A plugin whose structs have other sizes than the framework's while every
// other field of the handshake agrees (as when it was built against headers
// of an unreleased change with the same ABI number): its layout signature
// differs, and the loader must refuse it.
#include "kitewake/plugin/registration.hpp"

extern "C" __attribute__((visibility("default"))) const kitewake::kitewake_plugin_entry*
kitewake_plugin_entry_v1() {
  static kitewake::kitewake_plugin_entry entry{kitewake::local_handshake(KITEWAKE_VERSION_STRING), nullptr};
  entry.handshake.layout_signature ^= 1;  // one struct a byte off
  return &entry;
}
