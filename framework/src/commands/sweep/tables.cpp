#include "tables.hpp"

#include <fmt/format.h>

#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "kitewake/core/atomic_file.hpp"
#include "kitewake/core/error.hpp"
#include "kitewake/io/plot.hpp"
#include "../run_summary.hpp"
#include "case.hpp"

namespace fs = std::filesystem;

namespace kitewake {

namespace {

// The figures of a case from its summary.json (RunSummary, as optimize wrote
// it). The cost per iteration is the mean over the steps on the final NLP
// (for a wake case: the wake steps), which is what paper B's t_CPU compares.
nlohmann::json metrics(const fs::path& d) {
  nlohmann::json r = nlohmann::json::object();
  const nlohmann::json j = read_json(d / "out" / "summary.json");
  if (!j.is_object()) return r;
  const RunSummary s = read_run_summary(j);
  r["iterations"] = s.iterations;
  r["cpu_s"] = s.cpu_s;
  r["wall_s"] = s.wall_s;
  r["variables"] = s.variables;
  r["constraints"] = s.constraints;
  r["jacobian_nonzeros"] = s.jacobian_nonzeros;
  r["wake_blocks"] = s.wake_blocks;
  if (!s.objective.empty()) r["objective"] = s.objective;
  if (!s.objective_unit.empty()) r["objective_unit"] = s.objective_unit;
  if (s.avg_objective) r["avg_objective"] = *s.avg_objective;
  if (s.avg_tether_force_N) r["avg_tether_force_N"] = *s.avg_tether_force_N;
  if (s.avg_airspeed_mps) r["avg_airspeed_mps"] = *s.avg_airspeed_mps;
  if (s.half_period_s) r["half_period_s"] = *s.half_period_s;
  if (s.period_s) r["period_s"] = *s.period_s;
  if (!s.parameters.empty()) r["parameters"] = s.parameters;
  if (!s.steps.empty()) {
    r["final_nlp_iterations"] = s.final_nlp_iterations();
    r["cpu_per_iter_s"] = s.cpu_per_final_iteration();
    r["wall_per_iter_s"] = s.wall_per_final_iteration();
  }
  // With optimize.flat_directions: each quantity's relative change of the
  // objective held 5 % off (null where a bound determines it).
  const nlohmann::json f = read_json(d / "out" / "flat_directions.json");
  if (f.is_object() && f.contains("quantities"))
    for (const auto& q : f["quantities"])
      r["flat"][q.value("name", "")] = q.value("free", false) ? q["relative_change"] : nlohmann::json(nullptr);
  return r;
}

std::string csv_field(const nlohmann::json& v) {
  if (v.is_null()) return "";
  if (v.is_string()) {
    std::string s = v.get<std::string>();
    if (s.find_first_of(",\"") != std::string::npos) {
      std::string q = "\"";
      for (char ch : s) q += ch == '"' ? std::string("\"\"") : std::string(1, ch);
      return q + "\"";
    }
    return s;
  }
  if (v.is_number_float()) return fmt::format("{:.10g}", v.get<double>());
  return v.dump();
}

// The figure of merit of a case: the average of the output it maximized,
// or, in a summary written before that was recorded, the tether force.
const char* merit_key(const nlohmann::json& r) {
  return r.contains("avg_objective") ? "avg_objective" : "avg_tether_force_N";
}

// E of paper B Eq. 61 against `ref`: the objective's average (the tether
// force in paper B) and every design parameter (theta of Eq. 6), or the
// objective and the period T alone, which is what gives the paper's 145 %
// for NI from its own Table 4 (docs/validation.md).
double error_e(const nlohmann::json& r, const nlohmann::json& ref, bool force_and_period = false) {
  const char* key = merit_key(ref);
  if (!r.contains(key) || !ref.contains(key)) return NAN;
  const double f = r[key], f0 = ref[key];
  double e2 = std::pow((f - f0) / f0, 2);
  if (force_and_period) {
    if (!r.contains("half_period_s") || !ref.contains("half_period_s")) return NAN;
    const double t = r["half_period_s"], t0 = ref["half_period_s"];
    return std::sqrt(e2 + std::pow((t - t0) / t0, 2));
  }
  if (r.contains("parameters") && ref.contains("parameters"))
    for (const auto& [k, v0] : ref["parameters"].items())
      if (r["parameters"].contains(k) && v0.get<double>() != 0)
        e2 += std::pow((r["parameters"][k].get<double>() - v0.get<double>()) / v0.get<double>(), 2);
  return std::sqrt(e2);
}

// The cartesian sweep's plot: the objective's average against the first
// varied key, one line per combination of the others (e.g. a power curve
// with and without the wake; a pumping sweep's reel-out power).
void write_results_plot(const fs::path& out, const std::vector<Case>& cases, const std::vector<std::string>& keys,
                        const nlohmann::json& table) {
  std::string objective = "tether_force", unit = "N";
  for (const auto& row : table)
    if (row.contains("objective")) {
      objective = row["objective"].get<std::string>();
      unit = row.value("objective_unit", "");
    }
  // Forces and powers in kN and kW.
  const bool kilo = unit == "N" || unit == "W";
  PlotFigure f;
  f.title = "Sweep: average " + objective;
  f.xlabel = keys[0];
  f.ylabel = "average " + objective + (unit.empty() ? "" : kilo ? " [k" + unit + "]" : " [" + unit + "]");
  std::map<std::string, PlotSeries> lines;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const char* key = merit_key(table[i]);
    if (table[i].value("status", "") != "solved" || !table[i].contains(key)) continue;
    std::string rest;
    double x = NAN;
    for (const auto& ch : cases[i].changes) {
      if (ch.key == keys[0]) {
        try {
          x = std::stod(ch.value);
        } catch (...) {
        }
      } else {
        rest += (rest.empty() ? "" : ", ") + ch.key + "=" + ch.value;
      }
    }
    if (!std::isfinite(x)) continue;
    auto& l = lines[rest];
    l.label = rest.empty() ? "all" : rest;
    l.style = "line";
    l.x.push_back(x), l.y.push_back(table[i][key].get<double>() / (kilo ? 1e3 : 1.0));
  }
  for (auto& [k, l] : lines) f.series.push_back(l);
  if (f.series.empty()) return;
  // A sweep with and without the wake: the difference the wake makes beside, in % of the
  // no-induction case at the same value of the first key (paired by the
  // other keys).
  PlotPanel cost{"with the wake - without [%]", {}};
  for (const auto& [rest, with] : lines) {
    const std::size_t at = rest.find("optimize.induction=true");
    if (at == std::string::npos) continue;
    std::string ni_rest = rest;
    ni_rest.replace(at, std::string("optimize.induction=true").size(), "optimize.induction=false");
    const auto ni = lines.find(ni_rest);
    if (ni == lines.end()) continue;
    PlotSeries c{with.label, {}, {}, "line"};
    for (std::size_t i = 0; i < with.x.size(); ++i)
      for (std::size_t j = 0; j < ni->second.x.size(); ++j)
        if (ni->second.x[j] == with.x[i] && ni->second.y[j] != 0)
          c.x.push_back(with.x[i]), c.y.push_back(100 * (with.y[i] - ni->second.y[j]) / std::abs(ni->second.y[j]));
    if (!c.x.empty()) cost.series.push_back(std::move(c));
  }
  if (!cost.series.empty()) {
    f.panels = {{f.ylabel, f.series}, cost};
    f.series.clear();
  }
  try {
    write_plot_png(out / "results.png", f);
  } catch (const RunError& e) {
    fmt::print(stderr, "warning: {}\n", e.what());
  }
}

// Paper B Fig. 11: E against the CPU time per iteration, one series per
// varied key, and one point per paired case (several keys at once).
void write_tradeoff_plot(const fs::path& out, const SweepFile& s, const std::vector<Case>& cases,
                         const std::vector<std::string>& keys, const std::vector<nlohmann::json>& res,
                         const nlohmann::json& table) {
  PlotFigure f;
  f.title = "Accuracy against cost (paper B Fig. 11): E relative to the base case";
  f.xlabel = "CPU time per iteration on the final NLP [s]";
  const std::string e_key = s.figure_error_force_and_period ? "E_force_period" : "E";
  f.ylabel = s.figure_error_force_and_period ? "E (Eq. 61 over the force and T, as the paper's figures) [%]"
                                             : "E (Eq. 61, theta of Eq. 6) [%]";
  PlotSeries b{"base", {res[0].value("cpu_per_iter_s", 0.0)}, {0.0}, "markers"};
  f.series.push_back(b);
  for (const auto& k : keys) {
    PlotSeries p;
    p.label = k;
    p.style = "markers";
    for (std::size_t i = 1; i < cases.size(); ++i)
      if (cases[i].changes.size() == 1 && cases[i].changes[0].key == k && table[i][e_key].is_number())
        p.x.push_back(table[i].value("cpu_per_iter_s", 0.0)), p.y.push_back(100 * table[i][e_key].get<double>());
    if (!p.x.empty()) f.series.push_back(p);
  }
  for (std::size_t i = 1; i < cases.size(); ++i)
    if (cases[i].changes.size() > 1 && table[i][e_key].is_number())
      f.series.push_back({cases[i].label, {table[i].value("cpu_per_iter_s", 0.0)},
                          {100 * table[i][e_key].get<double>()}, "markers"});
  try {
    write_plot_png(out / "tradeoff.png", f);
  } catch (const RunError& e) {
    fmt::print(stderr, "warning: {}\n", e.what());
  }
}

}  // namespace

// results.csv and results.json (each case's result and metrics, its varied
// keys, its parameters and, against a base case, E of Eq. 61), then the plots.
void write_tables(const fs::path& out, const SweepFile& s, const std::vector<Case>& cases) {
  std::vector<nlohmann::json> res;
  for (const auto& c : cases) {
    nlohmann::json r = read_json(case_dir(out, c) / "result.json");
    r.update(metrics(case_dir(out, c)));
    res.push_back(std::move(r));
  }
  const bool has_base = s.mode != "cartesian" && s.include_base && res[0].value("status", "") == "solved";
  std::vector<std::string> keys;
  for (const auto& [k, v] : s.vary) keys.push_back(k);
  const std::vector<std::string> metrics{"status", "exit_code", "warm_start", "iterations", "final_nlp_iterations", "cpu_s",
                                         "cpu_per_iter_s", "wall_per_iter_s", "objective", "objective_unit", "avg_objective",
                                         "avg_tether_force_N", "avg_airspeed_mps",
                                         "half_period_s", "period_s"};
  std::set<std::string> params, flat;
  for (const auto& r : res) {
    if (r.contains("parameters"))
      for (const auto& [k, v] : r["parameters"].items()) params.insert(k);
    if (r.contains("flat"))
      for (const auto& [k, v] : r["flat"].items()) flat.insert(k);
  }
  std::string csv = "case,label";
  for (const auto& k : keys) csv.append(",").append(k);
  for (const auto& m : metrics) csv.append(",").append(m);
  for (const auto& p : params) csv.append(",").append(p);
  for (const auto& q : flat) csv.append(",flat_").append(q);
  if (has_base) csv += ",E,E_force_period";
  csv += "\n";
  nlohmann::json table = nlohmann::json::array();
  for (std::size_t i = 0; i < cases.size(); ++i) {
    nlohmann::json row = res[i];
    for (const auto& k : keys) row[k] = nullptr;
    for (const auto& ch : cases[i].changes) row[ch.key] = ch.value;
    if (has_base) {
      const double e = error_e(res[i], res[0]), et = error_e(res[i], res[0], true);
      row["E"] = std::isfinite(e) ? nlohmann::json(e) : nlohmann::json(nullptr);
      row["E_force_period"] = std::isfinite(et) ? nlohmann::json(et) : nlohmann::json(nullptr);
    }
    csv += fmt::format("{},{}", i, csv_field(cases[i].label));
    for (const auto& k : keys) csv.append(",").append(csv_field(row[k]));
    for (const auto& m : metrics) csv.append(",").append(csv_field(row.contains(m) ? row[m] : nlohmann::json(nullptr)));
    for (const auto& p : params)
      csv.append(",").append(csv_field(row.contains("parameters") && row["parameters"].contains(p) ? row["parameters"][p]
                                                                                       : nlohmann::json(nullptr)));
    for (const auto& q : flat)
      csv.append(",").append(csv_field(row.contains("flat") && row["flat"].contains(q) ? row["flat"][q]
                                                                                     : nlohmann::json(nullptr)));
    if (has_base) csv.append(",").append(csv_field(row["E"])).append(",").append(csv_field(row["E_force_period"]));
    csv += "\n";
    table.push_back(row);
  }
  write_file_atomically(out / "results.csv", csv);
  write_file_atomically(out / "results.json", table.dump(2) + "\n");
  if (s.mode == "cartesian") write_results_plot(out, cases, keys, table);
  if (has_base) write_tradeoff_plot(out, s, cases, keys, res, table);
}

}  // namespace kitewake
