#pragma once
// `optimize.sensitivities`: the optimum's derivatives by settings the
// components carry as parameters: the dynamics' (VariableInfo::setting,
// "dynamics.NAME") and an element wake's (ElementWakeModel::carried_settings,
// "wake.NAME"), from the KKT system at the solution (ocp/nlp_sensitivity.hpp):
// sensitivities.json and sensitivities.csv with the average outputs, the
// period and the design parameters per unit of each setting, the
// objective's derivative two ways (the envelope theorem and grad f . dx),
// and the range over which the active set holds; tangents.json, every
// variable's d x*/d p by name (a predictor for warm starts). A KKT system
// that cannot be solved is reported in sensitivities.json, not a failed run.
// Private to the commands.

#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "kitewake/ocp/periodic_ocp.hpp"
#include "kitewake/params/parameter_spec.hpp"

namespace kitewake {

// One entry of optimize.sensitivities, resolved against the components.
struct SensitivitySetting {
  std::string name;  // as written, e.g. "wake.core_radius"
  bool of_wake = false;  // a wake setting (else the dynamics')
  int index = 0;         // theta index, or the index among the wake's carried settings
  // The setting's declared range (its plugin's ParameterSpec): the range of
  // validity reported never leaves it (a core radius stays >= 0).
  double lower = -std::numeric_limits<double>::infinity();
  double upper = std::numeric_limits<double>::infinity();
};

// Every setting the components carry as a parameter, by its dotted name
// ("dynamics.wind_speed", "wake.core_radius"); `wake` may be null (no
// induction) or a steady wake (which carries none).
std::vector<std::string> carried_setting_names(const KiteDynamics& model, const WakeModel* wake);

// The entries of optimize.sensitivities resolved; InputError (naming the
// entry and what the components carry) for one they do not carry.
// The specs (may be null) give each setting's declared range.
std::vector<SensitivitySetting> plan_sensitivities(const KiteDynamics& model, const WakeModel* wake,
                                                   const std::vector<std::string>& names,
                                                   const ParameterSpec* dynamics_spec = nullptr,
                                                   const ParameterSpec* wake_spec = nullptr);
inline bool needs_wake_settings(const std::vector<SensitivitySetting>& s) {
  for (const auto& e : s)
    if (e.of_wake) return true;
  return false;
}

// `settings`: from plan_sensitivities; `r`: the final solve's result at x.
// The OCP carries the wake's settings if any entry is one.
void write_sensitivities(const std::filesystem::path& out, PeriodicOcp& ocp, const std::vector<double>& x,
                         const NlpResult& r, const std::vector<SensitivitySetting>& settings);

}  // namespace kitewake
