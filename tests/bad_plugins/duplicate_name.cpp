// Registers a plugin under the name of a built-in one ("free"): loading it next
// to the built-in convection plugins must fail with both files named.
#include "kitewake/plugin/registration.hpp"

namespace {
class Impostor final : public kitewake::ConvectionLawT<Impostor> {
 public:
  explicit Impostor(const kitewake::Parameters&) {}
  static kitewake::ParameterSpec parameters() { return kitewake::ParameterSpec("impostor"); }
  template <class S>
  kitewake::Vec3<S> velocity(const kitewake::ConvectionInput<S>& in) const {
    return in.wind;
  }
};
}  // namespace

KITEWAKE_PLUGIN_LIBRARY(registrar) { registrar.add<Impostor>("free", "6.6.6", "a second 'free'"); }
