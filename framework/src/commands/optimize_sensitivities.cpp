#include "optimize_sensitivities.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <nlohmann/json.hpp>

#include "kitewake/core/atomic_file.hpp"
#include "kitewake/core/error.hpp"
#include "kitewake/core/text.hpp"
#include "kitewake/ocp/nlp_sensitivity.hpp"

namespace kitewake {

std::vector<int> sensitivity_parameters(const KiteDynamics& model, const std::vector<std::string>& names) {
  const auto& P = model.layout().parameters;
  std::vector<std::string> carried;
  for (const auto& v : P)
    if (!v.setting.empty()) carried.push_back("dynamics." + v.setting);
  std::vector<int> out;
  for (const auto& n : names) {
    int found = -1;
    for (std::size_t k = 0; k < P.size(); ++k)
      if (!P[k].setting.empty() && n == "dynamics." + P[k].setting) found = static_cast<int>(k);
    if (found < 0)
      throw InputError(fmt::format("optimize.sensitivities: '{}' is not a setting the dynamics carries as a "
                                   "parameter ({})",
                                   n, carried.empty() ? "it carries none" : "it carries: " + join(carried)));
    out.push_back(found);
  }
  return out;
}

void write_sensitivities(const std::filesystem::path& out, PeriodicOcp& ocp, const std::vector<double>& x,
                         const NlpResult& r, const std::vector<std::string>& names, const std::vector<int>& theta) {
  const DaeLayout& L = ocp.model().layout();
  std::vector<int> vars;
  for (int k : theta) vars.push_back(ocp.theta_indices()[k]);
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
  for (std::size_t i = 0; i < theta.size(); ++i) {
    const auto& d = s.parameters[i];
    const VariableInfo& info = L.parameters[theta[i]];
    const double value = x[vars[i]];
    nlohmann::json p;
    p["setting"] = names[i];
    p["unit"] = info.unit;
    p["value"] = value;
    csv += fmt::format("{},{},{:.10g}", names[i], info.unit, value);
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
    // Where the first-order step holds: the active set is unchanged.
    p["valid_from"] = value - d.valid_down;
    p["valid_to"] = value + d.valid_up;
    p["limited_below_by"] = d.limit_down;
    p["limited_above_by"] = d.limit_up;
    csv += fmt::format(",{:.10g},{:.10g},{:.10g}\n", d.objective, value - d.valid_down, value + d.valid_up);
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
  for (std::size_t i = 0; i < theta.size(); ++i) {
    t["tangents"][names[i]] = s.parameters[i].dx;
    t["valid"][names[i]] = {-s.parameters[i].valid_down, s.parameters[i].valid_up};  // steps that keep the active set
  }
  write_file_atomically(out / "tangents.json", t.dump() + "\n");
}

}  // namespace kitewake
