#pragma once
// The four kinds of component. Each kind is one abstract interface under
// kitewake/interfaces/ and each plugin implements exactly one kind.

#include <optional>
#include <string_view>

namespace kitewake {

enum class ComponentKind : int {
  dynamics = 1,    // kite dynamics: a DAE (interfaces/kite_dynamics.hpp)
  wake = 2,        // wake representation (interfaces/wake_model.hpp)
  convection = 3,  // wake convection law (interfaces/convection_law.hpp)
  solver = 4,      // NLP backend (interfaces/nlp_backend.hpp)
};

constexpr std::string_view to_string(ComponentKind k) {
  switch (k) {
    case ComponentKind::dynamics: return "dynamics";
    case ComponentKind::wake: return "wake";
    case ComponentKind::convection: return "convection";
    case ComponentKind::solver: return "solver";
  }
  return "unknown";
}

constexpr std::optional<ComponentKind> kind_from_string(std::string_view s) {
  for (auto k : {ComponentKind::dynamics, ComponentKind::wake, ComponentKind::convection,
                 ComponentKind::solver})
    if (to_string(k) == s) return k;
  return std::nullopt;
}

}  // namespace kitewake
