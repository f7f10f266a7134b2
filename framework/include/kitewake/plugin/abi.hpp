#pragma once
// The plugin ABI handshake (gz-plugin's lesson): plain data, checked by the
// loader before it touches anything C++ in a plugin library. It records what
// must be equal on both sides of the boundary: the framework ABI number, the
// compiler's C++ ABI, the libstdc++ string ABI, the Eigen version and maximum
// alignment, and the sizes of the types that cross the boundary.
//
// Bump kAbiVersion whenever an interface, a struct passed through one, or the
// entry layout changes.

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "kitewake/core/scalar.hpp"
#include "kitewake/interfaces/convection_law.hpp"
#include "kitewake/interfaces/kite_dynamics.hpp"
#include "kitewake/interfaces/nlp_backend.hpp"
#include "kitewake/interfaces/wake_model.hpp"
#include "kitewake/params/parameter_spec.hpp"
#include "kitewake/params/value.hpp"

namespace kitewake {

inline constexpr std::uint32_t kAbiVersion = 9;  // 2: KiteDynamics::invariants; 3: periodic_guess, homotopy, position_index; 4: DaeLayout::control_symmetry; 5: NlpResult::linear_solver_seconds, the Adjoint1 scalar; 6: ElementTag::unit, ParamDecl::element_age, call_plugin; 7: VariableInfo::setting, PluginDescriptor::interface_name, SteadyOperatingPoint::wing_speed_ratio, SteadyInduction::near_axial_induction, ElementWakeModel::carried_settings and element_velocity with carried values; 8: DaeLayout::output_units, tether_length_index, reel_speed_index; 9: WakeElement::age, ElementWakeModel::reads_element_age
inline constexpr std::uint32_t kHandshakeMagic = 0x4b57504cu;  // "KWPL"
// The single exported symbol of a plugin library.
inline constexpr const char* kEntrySymbol = "kitewake_plugin_entry_v1";

extern "C" {
// Layout frozen for all versions: magic, size and ABI number come first so any
// kitewake can read them from any plugin.
struct kitewake_abi_handshake {
  std::uint32_t magic;
  std::uint32_t handshake_size;
  std::uint32_t abi_version;
  std::uint32_t gxx_abi_version;     // __GXX_ABI_VERSION
  std::uint32_t cxx11_string_abi;    // _GLIBCXX_USE_CXX11_ABI
  std::uint32_t eigen_version;       // world * 10000 + major * 100 + minor
  std::uint32_t eigen_max_align_bytes;
  std::uint32_t dual_directions;
  std::uint32_t sizeof_dual1;
  std::uint32_t sizeof_dual2;
  std::uint32_t sizeof_adjoint1;
  std::uint32_t sizeof_std_string;
  std::uint32_t sizeof_parameters;
  const char* kitewake_version;      // the framework version the plugin was built against
  std::uint64_t layout_signature;    // layout_signature(): the sizes and alignments of every struct that crosses
};
}

// The sizes and alignments of every struct passed through an interface or
// the registration (FNV-1a over them, in a fixed order): a header changed
// without an ABI bump, or a different compiler option that moves a member,
// changes it. (Sizes, not member offsets: a reordering of equal-size members
// is what kAbiVersion is for.)
// One plugin as its library registers it (plugin/registration.hpp): it
// crosses the library boundary, so its layout is part of the handshake.
struct PluginDescriptor {
  ComponentKind kind;
  std::string name;
  std::string version;
  std::string summary;
  ParameterSpec spec;
  std::function<std::unique_ptr<Component>(const Parameters&)> factory;
  // For wake plugins the face they provide ("element wake", "steady wake",
  // interfaces/wake_model.hpp); empty for the other kinds.
  std::string interface_name;
};

template <class... T>
constexpr std::uint64_t layout_hash() {
  std::uint64_t h = 1469598103934665603ull;
  for (const std::uint64_t v : {static_cast<std::uint64_t>(sizeof(T))..., static_cast<std::uint64_t>(alignof(T))...})
    h = (h ^ v) * 1099511628211ull;
  return h;
}
constexpr std::uint64_t layout_signature() {
  return layout_hash<SourceLocation, ComponentConfig, Value, Parameters, ParamDecl, ParameterSpec, SpecRule,
                     ComponentIdentity, VariableInfo, WingInfo, DaeLayout, DaeArguments<double>,
                     DaeArguments<Dual2>, WingState<double>, WingState<Dual2>, WakeElement<double>,
                     WakeElement<Dual2>, WakeElement<Adjoint1>, ElementTag, SheddingInput<double>,
                     SheddingInput<Dual2>, SteadyOperatingPoint<Dual2>, SteadyInduction<Dual2>,
                     ConvectionInput<double>, ConvectionInput<Dual2>, SparsityPattern, IterationInfo, NlpResult,
                     NlpWarmStart, PluginDescriptor>();
}

// The handshake as compiled into the translation unit that includes this
// header: the loader compares a plugin's handshake with its own.
inline kitewake_abi_handshake local_handshake(const char* version) {
  return kitewake_abi_handshake{
      kHandshakeMagic,
      static_cast<std::uint32_t>(sizeof(kitewake_abi_handshake)),
      kAbiVersion,
      static_cast<std::uint32_t>(__GXX_ABI_VERSION),
      static_cast<std::uint32_t>(_GLIBCXX_USE_CXX11_ABI),
      static_cast<std::uint32_t>(EIGEN_WORLD_VERSION * 10000 + EIGEN_MAJOR_VERSION * 100 +
                                 EIGEN_MINOR_VERSION),
      static_cast<std::uint32_t>(EIGEN_MAX_ALIGN_BYTES),
      static_cast<std::uint32_t>(kDualDirections),
      static_cast<std::uint32_t>(sizeof(Dual1)),
      static_cast<std::uint32_t>(sizeof(Dual2)),
      static_cast<std::uint32_t>(sizeof(Adjoint1)),
      static_cast<std::uint32_t>(sizeof(std::string)),
      static_cast<std::uint32_t>(sizeof(Parameters)),
      version,
      layout_signature(),
  };
}

}  // namespace kitewake
