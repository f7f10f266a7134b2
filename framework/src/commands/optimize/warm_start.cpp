#include "warm_start.hpp"

#include <fmt/format.h>

#include <nlohmann/json.hpp>
#include <cmath>
#include <cstdint>
#include <unordered_map>

#include "kitewake/core/error.hpp"
#include "kitewake/io/input_file.hpp"

namespace fs = std::filesystem;

namespace kitewake {

int by_name(const std::vector<std::string>& names, const std::vector<double>& values, const BlockNlp& nlp,
            std::vector<double>& x, std::string* first_missing) {
  std::unordered_map<std::string, double> map;
  for (std::size_t i = 0; i < names.size(); ++i) map[names[i]] = values[i];
  x.clear();
  int missing = 0;
  for (const auto& v : nlp.variables()) {
    const auto it = map.find(v.name);
    if (it == map.end()) {
      if (missing++ == 0 && first_missing) *first_missing = v.name;
      x.push_back(v.initial);
    } else {
      x.push_back(it->second);
    }
  }
  return missing;
}

std::vector<std::string> names_of(const BlockNlp& nlp) {
  std::vector<std::string> n;
  for (const auto& v : nlp.variables()) n.push_back(v.name);
  return n;
}

std::string problem_digest(const BlockNlp& nlp) {
  std::uint64_t h = 14695981039346656037ull;  // FNV-1a, 64 bits
  const auto bytes = [&](const void* p, std::size_t n) {
    for (std::size_t k = 0; k < n; ++k) h = (h ^ static_cast<const unsigned char*>(p)[k]) * 1099511628211ull;
  };
  const auto text = [&](const std::string& s) { bytes(s.data(), s.size() + 1); };  // with its end
  const auto number = [&](double v) { bytes(&v, sizeof v); };
  for (const auto& v : nlp.variables()) text(v.name), number(v.lower), number(v.upper);
  for (const auto& c : nlp.constraints_info()) text(c.name), number(c.lower), number(c.upper);
  return fmt::format("{:016x}", h);
}

namespace {
// Whether `sol` is a solution of `nlp` itself: see WarmStartPoint::same_problem.
bool is_own_solution(const OcpSolution& sol, const BlockNlp& nlp, const std::vector<double>& x) {
  const auto& C = nlp.constraints_info();
  if (sol.problem_digest.empty() || sol.problem_digest != problem_digest(nlp) ||
      sol.constraint_values.size() != C.size() || sol.constraint_names.size() != C.size())
    return false;
  std::vector<double> g;
  nlp.evaluate_si(x, g);
  for (std::size_t k = 0; k < C.size(); ++k) {
    if (sol.constraint_names[k] != C[k].name) return false;
    const double then = sol.constraint_values[k] / C[k].scale, now = g[k] / C[k].scale;
    if (!(std::abs(now - then) <= 1e-9 * (1 + std::abs(then)))) return false;
  }
  return true;
}
}  // namespace

OcpSolution parse_ocp_solution(const std::string& text, const std::string& origin) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const std::exception& e) {
    throw InputError("optimize.warm_start: " + origin + " is not JSON: " + e.what());
  }
  auto is_array_of = [&](const char* key, auto test) {
    if (!j.contains(key) || !j[key].is_array()) return false;
    for (const auto& v : j[key])
      if (!test(v)) return false;
    return true;
  };
  const auto numbers = [](const nlohmann::json& v) { return v.is_number(); };
  const auto strings = [](const nlohmann::json& v) { return v.is_string(); };
  if (!j.is_object() || !is_array_of("names", strings) || !is_array_of("values", numbers))
    throw InputError("optimize.warm_start: " + origin +
                     " is not a kitewake solution (names and values, equally many: strings and numbers)");
  OcpSolution s;
  s.names = j["names"].get<std::vector<std::string>>();
  s.values = j["values"].get<std::vector<double>>();
  if (j.contains("objective_reference") && j["objective_reference"].is_number())
    s.objective_reference = j["objective_reference"].get<double>();
  if (is_array_of("constraint_names", strings) && is_array_of("lambda", numbers)) {
    s.constraint_names = j["constraint_names"].get<std::vector<std::string>>();
    s.lambda = j["lambda"].get<std::vector<double>>();
  }
  if (is_array_of("z_lower", numbers) && is_array_of("z_upper", numbers)) {
    s.z_lower = j["z_lower"].get<std::vector<double>>();
    s.z_upper = j["z_upper"].get<std::vector<double>>();
  }
  if (j.contains("problem_digest") && j["problem_digest"].is_string() && is_array_of("constraint_values", numbers)) {
    s.problem_digest = j["problem_digest"].get<std::string>();
    s.constraint_values = j["constraint_values"].get<std::vector<double>>();
  }
  return s;
}

WarmStartSource warm_start_file(const fs::path& file) {
  // A solution is one compact JSON line: no line limit.
  const std::string text = read_input_file(file, "optimize.warm_start", {kMaxInputFileBytes, 0});
  return {file.string(), parse_ocp_solution(text, file.string())};
}

WarmStartPoint read_warm_start(const WarmStartSource& source, const BlockNlp& nlp) {
  const std::string& origin = source.origin;
  const OcpSolution& sol = source.solution;
  if (sol.names.size() != sol.values.size())
    throw InputError("optimize.warm_start: " + origin +
                     " is not a kitewake solution (names and values, equally many: strings and numbers)");
  std::vector<double> x;
  std::string first_missing;
  const int missing = by_name(sol.names, sol.values, nlp, x, &first_missing);
  if (missing == static_cast<int>(nlp.variables().size()))
    throw InputError("optimize.warm_start: " + origin + " shares no variable with this problem");
  if (missing > 0)
    fmt::print("warm start: {} variables not in {} (first: {}); those keep the guess\n", missing, origin,
               first_missing);
  WarmStartPoint w;
  w.missing = missing;
  w.x = std::move(x);
  if (sol.objective_reference) w.objective_reference = *sol.objective_reference;
  // Multipliers only when they are whole: else the point alone is used.
  const bool row_multipliers = !sol.lambda.empty() && sol.lambda.size() == sol.constraint_names.size();
  if (missing == 0 && row_multipliers) {
    std::unordered_map<std::string, double> lam;
    for (std::size_t k = 0; k < sol.lambda.size(); ++k) lam[sol.constraint_names[k]] = sol.lambda[k];
    const auto& C = nlp.constraints_info();
    const auto& V = nlp.variables();
    bool all = C.size() == lam.size();
    for (std::size_t k = 0; k < C.size() && all; ++k) {
      const auto it = lam.find(C[k].name);
      if (it == lam.end()) all = false;
      else w.warm.lambda.push_back(it->second * C[k].scale);
    }
    // The bounds' multipliers by variable name as well: the solution may
    // hold variables this problem does not have (a setting carried as a
    // parameter only where its sensitivity was asked for), in another order.
    const bool bound_multipliers = sol.z_lower.size() == sol.names.size() && sol.z_upper.size() == sol.names.size();
    if (all && bound_multipliers) {
      std::unordered_map<std::string, std::size_t> at;
      for (std::size_t i = 0; i < sol.names.size(); ++i) at[sol.names[i]] = i;
      for (std::size_t i = 0; i < V.size(); ++i) {
        const std::size_t f = at.at(V[i].name);  // every variable is in the solution (missing == 0)
        w.warm.z_lower.push_back(sol.z_lower[f] * V[i].scale);
        w.warm.z_upper.push_back(sol.z_upper[f] * V[i].scale);
      }
      w.has_multipliers = true;
      w.warm.barrier = 1e-6;
      w.same_problem = is_own_solution(sol, nlp, w.x);
      if (!w.same_problem) w.warm.bound_push = 0;  // the backend's own distance
    }
  }
  return w;
}

}  // namespace kitewake
