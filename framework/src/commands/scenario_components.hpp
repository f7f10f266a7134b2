#pragma once
// The wake and convection components a command builds from its scenario,
// asked for by what the command needs: a wake model of the faces it can use
// (interfaces/wake_model.hpp), with an error at the `wake:` key naming the
// model's face and what the command needs; and a convection law, refused
// beside a steady wake model (which transports its own wake).

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "kitewake/config/scenario.hpp"
#include "kitewake/interfaces/convection_law.hpp"
#include "kitewake/interfaces/wake_model.hpp"

namespace kitewake {

// What a command section needs of the wake, from the scenario's root: the
// faces it can use and its name in messages (e.g. "simulate mode field_map");
// nullopt when the file's settings use no wake.
struct WakeNeeds {
  std::vector<WakeFace> faces;
  std::string consumer;
  bool convection_required = true;  // false where the section's own rules ask for it
};
// The scenario spec's rules for the wake a section uses, checked by the
// loader from the plugins' registered faces (so `kitewake check` reports them
// at the key's line, with the file's other errors): the face; an element
// wake's convection law; no convection law beside a steady wake.
void add_wake_rules(ParameterSpec& scenario, const std::string& section,
                    std::function<std::optional<WakeNeeds>(const Parameters& root)> needs);

// The same checks when the components are built (for scenarios made in code).
// `consumer` names the command (and mode), e.g. "simulate mode field_map".
std::shared_ptr<const WakeModel> create_wake(const Scenario& sc, const std::vector<WakeFace>& serves,
                                             const std::string& consumer);
std::shared_ptr<const ElementWakeModel> create_element_wake(const Scenario& sc, const std::string& consumer);
// The convection law for an element wake; for a steady one, an error if the
// file gives one, else null.
std::shared_ptr<const ConvectionLaw> create_convection(const Scenario& sc, const WakeModel& wake);

}  // namespace kitewake
