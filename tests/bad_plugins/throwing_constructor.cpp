// A plugin whose constructor throws: creating it must give a clean error
// naming the plugin, its file and the reason.
#include <stdexcept>

#include "kitewake/plugin/registration.hpp"

namespace {
class Throwing final : public kitewake::ConvectionLawT<Throwing> {
 public:
  explicit Throwing(const kitewake::Parameters&) {
    throw std::runtime_error("deliberate failure in the constructor");
  }
  static kitewake::ParameterSpec parameters() { return kitewake::ParameterSpec("throws"); }
  template <class S>
  kitewake::Vec3<S> velocity(const kitewake::ConvectionInput<S>& in) const {
    return in.wind;
  }
};
}  // namespace

KITEWAKE_PLUGIN_LIBRARY(registrar) {
  registrar.add<Throwing>("throwing", "0.0.1", "Test-only: a constructor that throws");
}
