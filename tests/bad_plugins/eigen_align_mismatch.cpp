// A plugin compiled with another EIGEN_MAX_ALIGN_BYTES than the framework
// (CMake passes -DEIGEN_MAX_ALIGN_BYTES=0): the handshake records it and the
// loader must refuse the library, naming both values.
#include "kitewake/plugin/registration.hpp"

namespace {
class Unused final : public kitewake::ConvectionLawT<Unused> {
 public:
  explicit Unused(const kitewake::Parameters&) {}
  static kitewake::ParameterSpec parameters() { return kitewake::ParameterSpec("unused"); }
  template <class S>
  kitewake::Vec3<S> velocity(const kitewake::ConvectionInput<S>& in) const {
    return in.wind;
  }
};
}  // namespace

KITEWAKE_PLUGIN_LIBRARY(registrar) { registrar.add<Unused>("misaligned", "0.0.1", "unused"); }
