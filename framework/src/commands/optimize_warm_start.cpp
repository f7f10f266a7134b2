#include "optimize_warm_start.hpp"

#include <fmt/format.h>

#include <nlohmann/json.hpp>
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

WarmStartFile read_warm_start(const fs::path& file, const BlockNlp& nlp) {
  // A solution is one compact JSON line: no line limit.
  const std::string text = read_input_file(file, "optimize.warm_start", {kMaxInputFileBytes, 0});
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const std::exception& e) {
    throw InputError("optimize.warm_start: " + file.string() + " is not JSON: " + e.what());
  }
  if (!j.contains("names") || !j.contains("values") || j["names"].size() != j["values"].size())
    throw InputError("optimize.warm_start: " + file.string() + " is not a kitewake solution file");
  std::vector<std::string> names;
  std::vector<double> values;
  for (std::size_t i = 0; i < j["names"].size(); ++i)
    names.push_back(j["names"][i].get<std::string>()), values.push_back(j["values"][i].get<double>());
  std::vector<double> x;
  std::string first_missing;
  const int missing = by_name(names, values, nlp, x, &first_missing);
  if (missing == static_cast<int>(nlp.variables().size()))
    throw InputError("optimize.warm_start: " + file.string() + " shares no variable with this problem");
  if (missing > 0)
    fmt::print("warm start: {} variables not in {} (first: {}); those keep the guess\n", missing, file.string(),
               first_missing);
  WarmStartFile w;
  w.missing = missing;
  w.x = std::move(x);
  w.objective_reference = j.value("objective_reference", 0.0);
  if (missing == 0 && j.contains("lambda") && j.contains("constraint_names")) {
    std::unordered_map<std::string, double> lam;
    for (std::size_t k = 0; k < j["lambda"].size(); ++k) lam[j["constraint_names"][k].get<std::string>()] = j["lambda"][k].get<double>();
    const auto& C = nlp.constraints_info();
    const auto& V = nlp.variables();
    bool all = C.size() == lam.size();
    for (std::size_t k = 0; k < C.size() && all; ++k) {
      const auto it = lam.find(C[k].name);
      if (it == lam.end()) all = false;
      else w.warm.lambda.push_back(it->second * C[k].scale);
    }
    // The bounds' multipliers by variable name as well: the file may hold
    // variables this problem does not have (a setting carried as a parameter
    // only where its sensitivity was asked for), in another order.
    const bool bound_multipliers = j.contains("z_lower") && j.contains("z_upper") &&
                                   j["z_lower"].size() == names.size() && j["z_upper"].size() == names.size();
    if (all && bound_multipliers) {
      std::unordered_map<std::string, std::size_t> at;
      for (std::size_t i = 0; i < names.size(); ++i) at[names[i]] = i;
      for (std::size_t i = 0; i < V.size(); ++i) {
        const std::size_t f = at.at(V[i].name);  // every variable is in the file (missing == 0)
        w.warm.z_lower.push_back(j["z_lower"][f].get<double>() * V[i].scale);
        w.warm.z_upper.push_back(j["z_upper"][f].get<double>() * V[i].scale);
      }
      w.has_multipliers = true;
      w.warm.barrier = 1e-6;
    }
  }
  return w;
}

}  // namespace kitewake
