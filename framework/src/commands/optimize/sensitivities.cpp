#include "sensitivities.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <nlohmann/json.hpp>

#include "kitewake/core/atomic_file.hpp"
#include "kitewake/core/error.hpp"
#include "kitewake/core/text.hpp"
#include "kitewake/ocp/nlp_sensitivity.hpp"

namespace kitewake {

std::vector<std::string> carried_setting_names(const KiteDynamics& model, const WakeModel* wake) {
  std::vector<std::string> names;
  for (const auto& v : model.layout().parameters)
    if (!v.setting.empty()) names.push_back("dynamics." + v.setting);
  if (const auto* w = dynamic_cast<const ElementWakeModel*>(wake))
    for (const auto& c : w->carried_settings()) names.push_back("wake." + c.name);
  return names;
}

std::vector<SensitivitySetting> plan_sensitivities(const KiteDynamics& model, const WakeModel* wake,
                                                   const std::vector<std::string>& names,
                                                   const ParameterSpec* dynamics_spec, const ParameterSpec* wake_spec) {
  const auto& P = model.layout().parameters;
  const auto* element_wake = dynamic_cast<const ElementWakeModel*>(wake);
  const auto carried_by_wake = element_wake ? element_wake->carried_settings() : std::vector<CarriedSetting>{};
  std::vector<SensitivitySetting> out;
  for (const auto& n : names) {
    SensitivitySetting s{n, false, -1};
    for (std::size_t k = 0; k < P.size(); ++k)
      if (!P[k].setting.empty() && n == "dynamics." + P[k].setting) s.index = static_cast<int>(k);
    for (std::size_t k = 0; k < carried_by_wake.size(); ++k)
      if (n == "wake." + carried_by_wake[k].name) s = {n, true, static_cast<int>(k)};
    if (s.index < 0) {
      const auto carried = carried_setting_names(model, wake);
      std::string why = carried.empty() ? "they carry none" : "they carry: " + join(carried);
      if (n.rfind("wake.", 0) == 0 && !element_wake)
        why += wake ? "; a steady wake carries no settings" : "; a wake's settings need optimize.induction: true";
      throw InputError(
          fmt::format("optimize.sensitivities: '{}' is not a setting the components carry as a parameter ({})", n, why));
    }
    const ParameterSpec* spec = s.of_wake ? wake_spec : dynamics_spec;
    if (const ParamDecl* d = spec ? spec->find(n.substr(n.find('.') + 1)) : nullptr) s.lower = d->min, s.upper = d->max;
    out.push_back(s);
  }
  return out;
}

void write_sensitivities(const std::filesystem::path& out, PeriodicOcp& ocp, const std::vector<double>& x,
                         const NlpResult& r, const std::vector<SensitivitySetting>& settings) {
  const DaeLayout& L = ocp.model().layout();
  std::vector<int> vars;
  std::vector<std::string> units;
  for (const auto& e : settings) {
    if (e.of_wake && e.index >= static_cast<int>(ocp.wake_setting_indices().size()))
      throw RunError("optimize.sensitivities: the NLP does not carry the wake's settings");
    vars.push_back(e.of_wake ? ocp.wake_setting_indices()[e.index] : ocp.theta_indices()[e.index]);
    units.push_back(e.of_wake ? ocp.wake_setting_units()[e.index] : L.parameters[e.index].unit);
  }
  const auto t0 = std::chrono::steady_clock::now();
  NlpSensitivity s;
  try {
    s = nlp_sensitivity(ocp.nlp(), x, r, vars);
  } catch (const RunError& e) {
    // The optimum stands; only its derivatives are missing (e.g. a degenerate
    // active set): said in the file and on the console, not a failed run.
    fmt::print("sensitivities not computed: {}\n", e.what());
    write_file_atomically(out / "sensitivities.json", nlohmann::json{{"error", e.what()}}.dump(2) + "\n");
    return;
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  nlohmann::json j;
  j["kkt"] = {{"free_variables", s.free_variables}, {"variables_at_bounds", s.fixed_variables},
              {"active_rows", s.active_rows}, {"weakly_active", s.weakly_active}, {"residual", s.residual},
              {"seconds", seconds}};
  std::string csv = "setting,unit,value";
  for (const auto& o : L.outputs) csv += ",d_avg_" + o;
  csv += ",d_period_s";
  for (const auto& v : L.parameters)
    if (v.setting.empty()) csv += ",d_" + v.name + "_" + v.unit;
  csv += ",d_objective,valid_from,valid_to\n";
  const double period = x[ocp.period_index()];
  std::vector<std::pair<double, double>> valid_steps;  // per setting: the steps within the range of validity
  for (std::size_t i = 0; i < settings.size(); ++i) {
    const auto& d = s.parameters[i];
    const std::string& name = settings[i].name;
    const double value = x[vars[i]];
    nlohmann::json p;
    p["setting"] = name;
    p["unit"] = units[i];
    p["value"] = value;
    csv += fmt::format("{},{},{:.10g}", name, units[i], value);
    for (std::size_t o = 0; o < L.outputs.size(); ++o) {
      const double v = ocp.average_output_derivative(x, d.dx, static_cast<int>(o));
      p["d_avg"][L.outputs[o]] = v;
      csv += fmt::format(",{:.10g}", v);
    }
    const double dT = d.dx[ocp.period_index()];
    p["d_period_s"] = dT;
    p["period_s"] = period;
    csv += fmt::format(",{:.10g}", dT);
    for (std::size_t k = 0; k < L.parameters.size(); ++k) {
      if (!L.parameters[k].setting.empty()) continue;
      const double v = d.dx[ocp.theta_indices()[k]];
      p["d_design"][L.parameters[k].name + "_" + L.parameters[k].unit] = v;
      csv += fmt::format(",{:.10g}", v);
    }
    // The NLP's objective (the scaled negative average of the objective
    // output plus the regularization): its derivative by the envelope
    // theorem and along the step, which agree at a KKT point.
    p["d_objective"] = d.objective;
    p["d_objective_direct"] = d.objective_direct;
    // Where the first-order step holds: the active set is unchanged, and
    // the setting within its declared range.
    const SensitivitySetting& e = settings[i];
    const bool range_below = value - d.valid_down < e.lower, range_above = value + d.valid_up > e.upper;
    const double from = range_below ? e.lower : value - d.valid_down;
    const double to = range_above ? e.upper : value + d.valid_up;
    p["valid_from"] = from;
    p["valid_to"] = to;
    p["limited_below_by"] = range_below ? fmt::format("the setting's range ({} >= {:g})", name, e.lower) : d.limit_down;
    p["limited_above_by"] = range_above ? fmt::format("the setting's range ({} <= {:g})", name, e.upper) : d.limit_up;
    csv += fmt::format(",{:.10g},{:.10g},{:.10g}\n", d.objective, from, to);
    valid_steps.push_back({from - value, to - value});
    j["sensitivities"].push_back(p);
  }
  write_file_atomically(out / "sensitivities.json", j.dump(2) + "\n");
  write_file_atomically(out / "sensitivities.csv", csv);
  // The directions d x*/d p of every variable (by name, as solution.json):
  // a first-order predictor of the optimum at another value of the setting
  // (kitewake sweep's warm starts).
  nlohmann::json t;
  t["names"] = nlohmann::json::array();
  for (const auto& v : ocp.nlp().variables()) t["names"].push_back(v.name);
  for (std::size_t i = 0; i < settings.size(); ++i) {
    const std::string& name = settings[i].name;
    t["tangents"][name] = s.parameters[i].dx;
    t["valid"][name] = {valid_steps[i].first, valid_steps[i].second};  // steps that keep the active set
  }
  write_file_atomically(out / "tangents.json", t.dump() + "\n");
}

}  // namespace kitewake
