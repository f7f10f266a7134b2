// A plugin built with the other libstdc++ string ABI (CMake passes
// -D_GLIBCXX_USE_CXX11_ABI=0): the dynamic loader cannot resolve the
// framework's functions taking std::string, so the library does not even
// open and its handshake cannot be read. The loader must still say it is a
// string-ABI mismatch, not only dlopen's "undefined symbol".
#include "kitewake/plugin/registration.hpp"

namespace {
class OtherStringAbi final : public kitewake::ConvectionLawT<OtherStringAbi> {
 public:
  explicit OtherStringAbi(const kitewake::Parameters& p) : k_(p.get_real("factor")) {}
  static kitewake::ParameterSpec parameters() {
    kitewake::ParameterSpec s("other string ABI");
    s.real("factor", 1.0, "1", "A factor on the wind.");
    return s;
  }
  template <class S>
  kitewake::Vec3<S> velocity(const kitewake::ConvectionInput<S>& in) const {
    return in.wind * k_;
  }

 private:
  double k_;
};
}  // namespace

KITEWAKE_PLUGIN_LIBRARY(registrar) {
  registrar.add<OtherStringAbi>("other_string_abi", "0.0.1", "Test-only: built with the other string ABI");
}
