#include "run_summary.hpp"

namespace kitewake {

namespace {
template <class F>
void over_final_steps(const RunSummary& s, F f) {
  bool any = false;
  for (const auto& st : s.steps)
    if (st.final_nlp) f(st), any = true;
  if (!any && !s.steps.empty()) f(s.steps.back());
}

template <class T>
void put(nlohmann::json& j, const char* key, const std::optional<T>& v) {
  if (v) j[key] = *v;
}
template <class T>
std::optional<T> get(const nlohmann::json& j, const char* key) {
  if (!j.contains(key) || j[key].is_null()) return std::nullopt;
  return j[key].get<T>();
}
}  // namespace

int RunSummary::final_nlp_iterations() const {
  int n = 0;
  over_final_steps(*this, [&](const RunStep& st) { n += st.iterations; });
  return n;
}

double RunSummary::cpu_per_final_iteration() const {
  double cpu = 0;
  over_final_steps(*this, [&](const RunStep& st) { cpu += st.cpu_s; });
  const int n = final_nlp_iterations();
  return n > 0 ? cpu / n : 0.0;
}

double RunSummary::wall_per_final_iteration() const {
  double wall = 0;
  over_final_steps(*this, [&](const RunStep& st) { wall += st.wall_s; });
  const int n = final_nlp_iterations();
  return n > 0 ? wall / n : 0.0;
}

std::string objective_key(const std::string& output, const std::string& unit) {
  std::string u;  // m/s -> mps, m^2 -> m2
  for (char c : unit)
    if (c == '/') u += 'p';
    else if (c != '^') u += c;
  return "avg_" + output + "_" + u;
}

void write_run_summary(const RunSummary& s, nlohmann::json& j) {
  j["status"] = s.status;
  nlohmann::json steps = nlohmann::json::array();
  for (const auto& st : s.steps)
    steps.push_back({{"step", st.step},
                     {"status", st.status},
                     {"solver_status", st.solver_status},
                     {"iterations", st.iterations},
                     {"cpu_s", st.cpu_s},
                     {"wall_s", st.wall_s},
                     {"final_nlp", st.final_nlp},
                     {"cpu_per_iter_s", st.iterations > 0 ? st.cpu_s / st.iterations : 0.0},
                     {"objective", st.objective}});
  j["steps"] = steps;
  j["iterations"] = s.iterations;
  j["cpu_s"] = s.cpu_s;
  j["cpu_per_iter_s"] = s.iterations > 0 ? s.cpu_s / s.iterations : 0.0;
  j["wall_s"] = s.wall_s;
  j["variables"] = s.variables;
  j["constraints"] = s.constraints;
  j["jacobian_nonzeros"] = s.jacobian_nonzeros;
  j["wake_blocks"] = s.wake_blocks;
  if (!s.objective.empty()) j["objective"] = s.objective;
  if (!s.objective_unit.empty()) j["objective_unit"] = s.objective_unit;
  put(j, "avg_objective", s.avg_objective);
  // The same average by its own name and unit (e.g. avg_reel_out_power_W).
  if (s.avg_objective && !s.objective.empty() && !s.objective_unit.empty())
    j[objective_key(s.objective, s.objective_unit)] = *s.avg_objective;
  put(j, "avg_tether_force_N", s.avg_tether_force_N);
  put(j, "avg_airspeed_mps", s.avg_airspeed_mps);
  put(j, "half_period_s", s.half_period_s);
  put(j, "period_s", s.period_s);
  for (const auto& [name, value] : s.parameters) j["parameters"][name] = value;
  if (s.warm_start) {
    nlohmann::json w;
    w["file"] = s.warm_start->file;
    if (s.warm_start->used) w["used"] = *s.warm_start->used;
    if (!s.warm_start->note.empty()) w["note"] = s.warm_start->note;
    j["warm_start"] = w;
  }
}

RunSummary read_run_summary(const nlohmann::json& j) {
  RunSummary s;
  if (!j.is_object()) return s;
  try {
    s.status = j.value("status", "failed");
    if (j.contains("steps"))
      for (const auto& st : j["steps"])
        s.steps.push_back({st.value("step", ""), st.value("status", ""), st.value("solver_status", ""),
                           st.value("iterations", 0), st.value("cpu_s", 0.0), st.value("wall_s", 0.0),
                           st.value("final_nlp", false), st.value("objective", 0.0)});
    s.iterations = j.value("iterations", 0);
    s.cpu_s = j.value("cpu_s", 0.0);
    s.wall_s = j.value("wall_s", 0.0);
    s.variables = j.value("variables", 0);
    s.constraints = j.value("constraints", 0);
    s.jacobian_nonzeros = j.value("jacobian_nonzeros", 0);
    s.wake_blocks = j.value("wake_blocks", 0);
    s.objective = j.value("objective", "");
    s.objective_unit = j.value("objective_unit", "");
    s.avg_objective = get<double>(j, "avg_objective");
    s.avg_tether_force_N = get<double>(j, "avg_tether_force_N");
    s.avg_airspeed_mps = get<double>(j, "avg_airspeed_mps");
    s.half_period_s = get<double>(j, "half_period_s");
    s.period_s = get<double>(j, "period_s");
    if (j.contains("parameters"))
      for (const auto& [k, v] : j["parameters"].items()) s.parameters[k] = v.get<double>();
    if (j.contains("warm_start")) {
      const auto& w = j["warm_start"];
      s.warm_start = RunWarmStart{w.value("file", ""), get<bool>(w, "used"), w.value("note", "")};
    }
  } catch (const nlohmann::json::exception&) {
    s.status = "failed";  // a summary that is not one (a partly written or foreign file)
  }
  return s;
}

}  // namespace kitewake
