#include "scenario_components.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "kitewake/core/error.hpp"

namespace kitewake {

namespace {

std::string at(const Scenario& sc, const ComponentConfig& c) {
  return c.location.file.empty() ? sc.file.string() : c.location.to_string();
}

const char* face_text(WakeFace f) {
  return f == WakeFace::element ? "an element wake model (vortex loops or dipoles, paper B)"
                                : "a steady wake model (paper T: the induction at one wing on its loop)";
}

std::string face_mismatch(const std::string& type, WakeFace face, const WakeNeeds& needs) {
  return fmt::format("'{}' is {}; {} needs {}", type, face_text(face), needs.consumer,
                     needs.faces.front() == WakeFace::element
                         ? "an element wake (e.g. vortex_loop, vortex_dipole, hybrid)"
                         : "a steady wake (e.g. trevisi_steady, gaunaa, momentum)");
}

std::string steady_with_convection(const std::string& type) {
  return fmt::format("not used with the steady wake model '{}' (paper T's closure transports its wake); remove it",
                     type);
}

}  // namespace

void add_wake_rules(ParameterSpec& scenario, const std::string& section,
                    std::function<std::optional<WakeNeeds>(const Parameters& root)> needs) {
  using Why = std::optional<std::string>;
  auto face_of = [](const ComponentConfig& c) -> std::optional<WakeFace> {
    if (c.interface_name == to_string(WakeFace::element)) return WakeFace::element;
    if (c.interface_name == to_string(WakeFace::steady)) return WakeFace::steady;
    return std::nullopt;
  };
  scenario.rule({"wake", section}, [=](const Parameters& root) -> Why {
    const auto n = needs(root);
    const ComponentConfig& w = root.get_component("wake");
    const auto face = face_of(w);
    if (!n || !face || std::find(n->faces.begin(), n->faces.end(), *face) != n->faces.end()) return std::nullopt;
    return face_mismatch(w.type, *face, *n);
  });
  scenario.rule({"convection", section}, [=](const Parameters& root) -> Why {
    const auto n = needs(root);
    const ComponentConfig& w = root.get_component("wake");
    const ComponentConfig& c = root.get_component("convection");
    const auto face = face_of(w);
    if (!n || !face || std::find(n->faces.begin(), n->faces.end(), *face) == n->faces.end()) return std::nullopt;
    if (*face == WakeFace::steady && !c.type.empty()) return steady_with_convection(w.type);
    if (*face == WakeFace::element && c.type.empty() && n->convection_required)
      return fmt::format("convection: required for {} with the element wake '{}' (free, far or near)", n->consumer,
                         w.type);
    return std::nullopt;
  });
}

std::shared_ptr<const WakeModel> create_wake(const Scenario& sc, const std::vector<WakeFace>& serves,
                                             const std::string& consumer) {
  const ComponentConfig& c = sc.root.get_component("wake");
  auto wake = sc.registry->create_as<WakeModel>(c, ComponentKind::wake, "wake model");
  if (std::find(serves.begin(), serves.end(), wake->face()) == serves.end())
    throw InputError(fmt::format("{}: wake: {}", at(sc, c), face_mismatch(c.type, wake->face(), {serves, consumer})));
  return wake;
}

std::shared_ptr<const ElementWakeModel> create_element_wake(const Scenario& sc, const std::string& consumer) {
  return std::dynamic_pointer_cast<const ElementWakeModel>(create_wake(sc, {WakeFace::element}, consumer));
}

std::shared_ptr<const ConvectionLaw> create_convection(const Scenario& sc, const WakeModel& wake) {
  const ComponentConfig& c = sc.root.get_component("convection");
  if (wake.face() == WakeFace::steady) {
    if (!c.type.empty())
      throw InputError(fmt::format("{}: convection: {}", at(sc, c), steady_with_convection(sc.root.get_component("wake").type)));
    return nullptr;
  }
  if (c.type.empty())
    throw InputError(sc.file.string() + ": convection: an element wake needs a convection law (free, far or near)");
  return sc.registry->create_as<ConvectionLaw>(c, ComponentKind::convection, "convection law");
}

}  // namespace kitewake
