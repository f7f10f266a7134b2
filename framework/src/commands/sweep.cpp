#include "kitewake/commands/sweep.hpp"

#include <fcntl.h>
#include <sys/prctl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <optional>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <thread>

#include "kitewake/commands/command_table.hpp"
#include "kitewake/core/atomic_file.hpp"
#include "kitewake/core/error.hpp"
#include "kitewake/io/input_file.hpp"
#include "kitewake/io/plot.hpp"
#include "../config/scenario_yaml.hpp"

namespace fs = std::filesystem;

namespace kitewake {

namespace {

struct Change {
  std::string key, value;  // dotted key, YAML scalar text
};

struct Case {
  int index = 0;
  std::vector<Change> changes;  // empty: the base case
  std::string label;
  int parent = -1;  // the neighbour it is warm-started from (-1: none)
};

struct SweepFile {
  fs::path base;
  std::string mode = "one_at_a_time";
  bool include_base = true;
  int workers = 0;
  bool warm_start = true;  // from the case's neighbour
  std::vector<std::pair<std::string, std::vector<std::string>>> vary;
};

std::string where(const fs::path& f, const YAML::Node& n) {
  return fmt::format("{}:{}:{}", f.string(), n.Mark().line + 1, n.Mark().column + 1);
}

std::string scalar_text(double v) {
  std::string s = fmt::format("{:.10g}", v);
  return s;
}

// A list of scalars, or {from, to, count} (evenly spaced), or {from, to, step}.
std::vector<std::string> values_of(const fs::path& f, const std::string& key, const YAML::Node& n) {
  std::vector<std::string> v;
  if (n.IsSequence()) {
    for (const auto& e : n) {
      if (!e.IsScalar()) throw InputError(where(f, e) + ": vary." + key + ": values must be scalars");
      v.push_back(e.Scalar());
    }
  } else if (n.IsMap()) {
    for (const auto& kv : n) {
      const std::string k = kv.first.Scalar();
      if (k != "from" && k != "to" && k != "count" && k != "step")
        throw InputError(where(f, kv.first) + ": vary." + key + ": unknown key '" + k + "' (from, to, count or step)");
    }
    if (!n["from"] || !n["to"] || (!n["count"] == !n["step"]))
      throw InputError(where(f, n) + ": vary." + key + ": a range needs from, to and one of count or step");
    const double a = n["from"].as<double>(), b = n["to"].as<double>();
    if (n["count"]) {
      const int c = n["count"].as<int>();
      if (c < 1) throw InputError(where(f, n["count"]) + ": vary." + key + ".count must be at least 1");
      for (int i = 0; i < c; ++i) v.push_back(scalar_text(c == 1 ? a : a + (b - a) * i / (c - 1)));
    } else {
      const double s = n["step"].as<double>();
      if (!(s > 0) || b < a) throw InputError(where(f, n["step"]) + ": vary." + key + ": step must be > 0 and to >= from");
      for (int i = 0; a + i * s <= b + 1e-9 * std::abs(s); ++i) v.push_back(scalar_text(a + i * s));
    }
  } else {
    throw InputError(where(f, n) + ": vary." + key + ": give a list of values or a range {from, to, count}");
  }
  if (v.empty()) throw InputError(where(f, n) + ": vary." + key + ": no values");
  return v;
}

SweepFile read_sweep(const fs::path& file) {
  YAML::Node root;
  const std::string text = read_input_file(file);
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(fmt::format("{}:{}:{}: YAML syntax error: {}", file.string(), e.mark.line + 1, e.mark.column + 1, e.msg));
  }
  if (!root.IsMap()) throw InputError(file.string() + ": a sweep file is a map (base, mode, vary, ...)");
  SweepFile s;
  for (const auto& kv : root) {
    const std::string k = kv.first.Scalar();
    if (k == "base") s.base = kv.second.Scalar();
    else if (k == "mode") {
      s.mode = kv.second.Scalar();
      if (s.mode != "one_at_a_time" && s.mode != "cartesian")
        throw InputError(where(file, kv.second) + ": mode: '" + s.mode + "' is not one_at_a_time or cartesian");
    } else if (k == "include_base") s.include_base = kv.second.as<bool>();
    else if (k == "workers") s.workers = kv.second.as<int>();
    else if (k == "warm_start") {
      const std::string w = kv.second.Scalar();
      if (w != "neighbour" && w != "none")
        throw InputError(where(file, kv.second) + ": warm_start: '" + w + "' is not neighbour or none");
      s.warm_start = w == "neighbour";
    }
    else if (k == "vary") {
      if (!kv.second.IsMap()) throw InputError(where(file, kv.second) + ": vary: a map of dotted keys to values");
      for (const auto& e : kv.second) s.vary.emplace_back(e.first.Scalar(), values_of(file, e.first.Scalar(), e.second));
    } else {
      throw InputError(where(file, kv.first) + ": unknown key '" + k +
                       "' (base, mode, include_base, workers, warm_start, vary)");
    }
  }
  if (s.base.empty()) throw InputError(file.string() + ": base: required (the scenario file to vary)");
  if (s.vary.empty()) throw InputError(file.string() + ": vary: required (the keys to vary)");
  if (s.base.is_relative()) s.base = fs::absolute(file).parent_path() / s.base;
  return s;
}

std::vector<Case> make_cases(const SweepFile& s) {
  std::vector<Case> cases;
  auto label = [](const std::vector<Change>& c) {
    std::string l;
    for (const auto& x : c) l += (l.empty() ? "" : ", ") + x.key + "=" + x.value;
    return l.empty() ? std::string("base") : l;
  };
  if (s.mode == "one_at_a_time") {
    if (s.include_base) cases.push_back({0, {}, "base"});
    for (const auto& [k, vals] : s.vary)
      for (const auto& v : vals) cases.push_back({0, {{k, v}}, ""});
  } else {
    std::vector<std::vector<Change>> acc{{}};
    for (const auto& [k, vals] : s.vary) {
      std::vector<std::vector<Change>> next;
      for (const auto& a : acc)
        for (const auto& v : vals) {
          auto b = a;
          b.push_back({k, v});
          next.push_back(std::move(b));
        }
      acc = std::move(next);
    }
    for (auto& a : acc) cases.push_back({0, std::move(a), ""});
  }
  for (std::size_t i = 0; i < cases.size(); ++i) {
    cases[i].index = static_cast<int>(i);
    if (cases[i].label.empty()) cases[i].label = label(cases[i].changes);
  }
  return cases;
}

std::optional<double> number(const std::string& v) {
  try {
    std::size_t n = 0;
    const double d = std::stod(v, &n);
    if (n == v.size()) return d;
  } catch (...) {
  }
  return std::nullopt;
}

// The base scenario's value at a dotted key, as validated (so a default the
// file does not spell out counts), if it is a number.
std::optional<double> base_number(const Parameters& root, const std::string& key) {
  const Parameters* p = &root;
  std::stringstream ss(key);
  std::vector<std::string> parts;
  for (std::string part; std::getline(ss, part, '.');) parts.push_back(part);
  for (std::size_t i = 0; i < parts.size(); ++i) {
    if (!p || !p->contains(parts[i])) return std::nullopt;
    const Value& v = p->at(parts[i]);
    if (i + 1 < parts.size()) {
      const auto* c = std::get_if<ComponentConfig>(&v);
      p = c ? c->parameters.get() : nullptr;
      continue;
    }
    if (const auto* d = std::get_if<double>(&v)) return *d;
    if (const auto* n = std::get_if<std::int64_t>(&v)) return static_cast<double>(*n);
  }
  return std::nullopt;
}

// Each case's neighbour to warm-start from, fixed before anything runs so
// that the table does not depend on which process finishes first (a case
// waits for its neighbour). One at a time: the nearest of the base value and
// the key's values between the case's and the base's (so a list fanning out
// from the base is a chain from it); without a base, the previous value in
// the list. Cartesian: the case one step back in the first key that is not
// at its first value (a spanning tree of the grid from the first case). So
// the cases form chains along the first key, the abscissa of results.png,
// at fixed values of the others: a power curve's wake cases start from the
// wake case of the neighbouring wind speed, which has the same variables.
void assign_neighbours(std::vector<Case>& cases, const SweepFile& s) {
  if (!s.warm_start) return;
  if (s.mode == "cartesian") {
    std::vector<std::size_t> radix;
    for (const auto& [k, v] : s.vary) radix.push_back(v.size());
    for (auto& c : cases) {
      std::vector<std::size_t> digit(radix.size());
      std::size_t r = static_cast<std::size_t>(c.index);
      for (std::size_t j = radix.size(); j-- > 0;) digit[j] = r % radix[j], r /= radix[j];
      std::size_t j = 0;
      while (j < radix.size() && digit[j] == 0) ++j;
      if (j == radix.size()) continue;
      --digit[j];
      std::size_t p = 0;
      for (std::size_t k = 0; k < radix.size(); ++k) p = p * radix[k] + digit[k];
      c.parent = static_cast<int>(p);
    }
    return;
  }
  const Scenario base = load_scenario(s.base);
  for (auto& c : cases) {
    if (c.changes.empty()) continue;
    const Change& ch = c.changes[0];
    std::vector<const Case*> same;  // earlier cases of the same key, in list order
    for (const auto& o : cases)
      if (&o != &c && !o.changes.empty() && o.changes[0].key == ch.key) same.push_back(&o);
    if (!s.include_base) {
      for (const Case* o : same)
        if (o->index < c.index) c.parent = o->index;
      continue;
    }
    c.parent = 0;
    const auto v = number(ch.value), b = base_number(base.root, ch.key);
    if (!v || !b) continue;
    double best = std::abs(*v - *b);
    for (const Case* o : same) {
      const auto w = number(o->changes[0].value);
      if (w && (*w - *v) * (*b - *w) > 0 && std::abs(*w - *v) < best) best = std::abs(*w - *v), c.parent = o->index;
    }
  }
}

// The base scenario with the case's changes, relative paths made absolute,
// and the warm start from `warm` (a solution.json) if given.
std::string case_yaml(const fs::path& base, const Case& c, const fs::path& warm = {}) {
  YAML::Node root = load_scenario_yaml(base);
  if (!warm.empty()) {
    if (!root["optimize"] || !root["optimize"].IsMap()) root["optimize"] = YAML::Node(YAML::NodeType::Map);
    root["optimize"]["warm_start"] = warm.string();
    root["optimize"]["warm_start_fallback"] = true;
  }
  for (const auto& ch : c.changes) {
    std::vector<std::string> parts;
    std::stringstream ss(ch.key);
    for (std::string p; std::getline(ss, p, '.');) parts.push_back(p);
    std::vector<YAML::Node> chain{root};
    for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
      YAML::Node next = chain.back()[parts[i]];
      if (next.IsScalar()) {  // `convection: far` -> `convection: {type: far}`
        const std::string t = next.Scalar();
        next = YAML::Node(YAML::NodeType::Map);
        next["type"] = t;
        chain.back()[parts[i]] = next;
      }
      chain.push_back(chain.back()[parts[i]]);
    }
    chain.back()[parts.back()] = YAML::Load(ch.value);
  }
  YAML::Emitter e;
  e << root;
  return std::string("# generated by kitewake sweep: ") + c.label + "\n" + e.c_str() + "\n";
}

fs::path case_dir(const fs::path& out, const Case& c) { return out / "cases" / fmt::format("{:03d}", c.index); }

bool finished(const fs::path& out, const Case& c) { return fs::exists(case_dir(out, c) / "result.json"); }

std::string host_name() {
  char h[256] = {};
  gethostname(h, sizeof h - 1);
  return h;
}

// Claims a case with an exclusively created file; a claim of a dead process
// on this host is taken over.
bool claim(const fs::path& out, const Case& c) {
  const fs::path f = case_dir(out, c) / "claim";
  for (int attempt = 0; attempt < 2; ++attempt) {
    const int fd = ::open(f.c_str(), O_CREAT | O_EXCL | O_WRONLY, 0644);
    if (fd >= 0) {
      const std::string s = fmt::format("{} {}\n", host_name(), ::getpid());
      const auto w = ::write(fd, s.data(), s.size());
      (void)w;
      ::close(fd);
      return true;
    }
    std::ifstream in(f);
    std::string host;
    long pid = 0;
    in >> host >> pid;
    if (host == host_name() && pid > 0 && ::kill(static_cast<pid_t>(pid), 0) != 0) fs::remove(f);
    else return false;
  }
  return false;
}

int env_int(const char* a, const char* b) {
  for (const char* n : {a, b})
    if (const char* v = std::getenv(n)) return std::atoi(v);
  return -1;
}

nlohmann::json read_json(const fs::path& f) {
  std::ifstream in(f);
  if (!in) return nullptr;
  try {
    nlohmann::json j;
    in >> j;
    return j;
  } catch (...) {
    return nullptr;
  }
}

// The figures of a case from its summary.json. The cost per iteration is the
// mean over the steps on the final NLP (for a wake case: the wake steps),
// which is what paper B's t_CPU compares.
nlohmann::json metrics(const fs::path& d) {
  nlohmann::json r = nlohmann::json::object();
  const nlohmann::json s = read_json(d / "out" / "summary.json");
  if (!s.is_object()) return r;
  for (const char* k : {"iterations", "cpu_s", "wall_s", "avg_tether_force_N", "avg_airspeed_mps", "half_period_s",
                        "period_s", "variables", "constraints", "jacobian_nonzeros", "wake_blocks"})
    if (s.contains(k)) r[k] = s[k];
  if (s.contains("parameters")) r["parameters"] = s["parameters"];
  if (s.contains("steps") && !s["steps"].empty()) {
    int its = 0;
    double cpu = 0, wall = 0;
    for (const auto& st : s["steps"])
      if (st.value("final_nlp", false)) its += st.value("iterations", 0), cpu += st.value("cpu_s", 0.0), wall += st.value("wall_s", 0.0);
    if (its == 0) {
      const auto& last = s["steps"].back();
      its = last.value("iterations", 0), cpu = last.value("cpu_s", 0.0), wall = last.value("wall_s", 0.0);
    }
    r["final_nlp_iterations"] = its;
    r["cpu_per_iter_s"] = its > 0 ? cpu / its : 0.0;
    r["wall_per_iter_s"] = its > 0 ? wall / its : 0.0;
  }
  return r;
}

// result.json of a finished case: its exit code and status.
void record(const fs::path& out, const Case& c, int code, double wall) {
  const fs::path d = case_dir(out, c);
  nlohmann::json r;
  r["case"] = c.index;
  r["label"] = c.label;
  r["exit_code"] = code;
  r["sweep_wall_s"] = wall;
  const nlohmann::json s = read_json(d / "out" / "summary.json");
  r["status"] = code == 2 ? "bad_input" : (s.is_object() ? s.value("status", "failed") : "failed");
  // Where it started from: its neighbour's solution, or the homotopy.
  if (s.is_object() && s.contains("warm_start") && c.parent >= 0) {
    const auto& w = s["warm_start"];
    r["warm_start"] = w.value("used", false)
                          ? fmt::format("case {}", c.parent)
                          : fmt::format("homotopy (case {}: {})", c.parent, w.value("note", std::string("not used")));
  } else {
    r["warm_start"] = c.parent >= 0 ? fmt::format("homotopy (no warm start from case {})", c.parent) : "homotopy";
  }
  write_file_atomically(d / "result.json", r.dump(2) + "\n");
  fs::remove(d / "claim");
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

// E of paper B Eq. 61 against `ref`: the force and every design parameter.
double error_e(const nlohmann::json& r, const nlohmann::json& ref) {
  if (!r.contains("avg_tether_force_N") || !ref.contains("avg_tether_force_N")) return NAN;
  const double f = r["avg_tether_force_N"], f0 = ref["avg_tether_force_N"];
  double e2 = std::pow((f - f0) / f0, 2);
  if (r.contains("parameters") && ref.contains("parameters"))
    for (const auto& [k, v0] : ref["parameters"].items())
      if (r["parameters"].contains(k) && v0.get<double>() != 0)
        e2 += std::pow((r["parameters"][k].get<double>() - v0.get<double>()) / v0.get<double>(), 2);
  return std::sqrt(e2);
}

void write_tables(const fs::path& out, const SweepFile& s, const std::vector<Case>& cases) {
  std::vector<nlohmann::json> res;
  for (const auto& c : cases) {
    nlohmann::json r = read_json(case_dir(out, c) / "result.json");
    r.update(metrics(case_dir(out, c)));
    res.push_back(std::move(r));
  }
  const bool has_base = s.mode == "one_at_a_time" && s.include_base && res[0].value("status", "") == "solved";
  std::vector<std::string> keys;
  for (const auto& [k, v] : s.vary) keys.push_back(k);
  const std::vector<std::string> metrics{"status", "exit_code", "warm_start", "iterations", "final_nlp_iterations", "cpu_s",
                                         "cpu_per_iter_s", "wall_per_iter_s", "avg_tether_force_N", "avg_airspeed_mps",
                                         "half_period_s", "period_s"};
  std::set<std::string> params;
  for (const auto& r : res)
    if (r.contains("parameters"))
      for (const auto& [k, v] : r["parameters"].items()) params.insert(k);
  std::string csv = "case,label";
  for (const auto& k : keys) csv.append(",").append(k);
  for (const auto& m : metrics) csv.append(",").append(m);
  for (const auto& p : params) csv.append(",").append(p);
  if (has_base) csv += ",E";
  csv += "\n";
  nlohmann::json table = nlohmann::json::array();
  for (std::size_t i = 0; i < cases.size(); ++i) {
    nlohmann::json row = res[i];
    for (const auto& k : keys) row[k] = nullptr;
    for (const auto& ch : cases[i].changes) row[ch.key] = ch.value;
    if (has_base) {
      const double e = error_e(res[i], res[0]);
      row["E"] = std::isfinite(e) ? nlohmann::json(e) : nlohmann::json(nullptr);
    }
    csv += fmt::format("{},{}", i, csv_field(cases[i].label));
    for (const auto& k : keys) csv.append(",").append(csv_field(row[k]));
    for (const auto& m : metrics) csv.append(",").append(csv_field(row.contains(m) ? row[m] : nlohmann::json(nullptr)));
    for (const auto& p : params)
      csv.append(",").append(csv_field(row.contains("parameters") && row["parameters"].contains(p) ? row["parameters"][p]
                                                                                       : nlohmann::json(nullptr)));
    if (has_base) csv.append(",").append(csv_field(row["E"]));
    csv += "\n";
    table.push_back(row);
  }
  write_file_atomically(out / "results.csv", csv);
  write_file_atomically(out / "results.json", table.dump(2) + "\n");
  if (s.mode == "cartesian") {
    // The average tether force against the first varied key, one line per
    // combination of the others (e.g. a power curve with and without the wake).
    PlotFigure f;
    f.title = "Sweep: average tether force";
    f.xlabel = keys[0];
    f.ylabel = "average tether force [kN]";
    std::map<std::string, PlotSeries> lines;
    for (std::size_t i = 0; i < cases.size(); ++i) {
      if (table[i].value("status", "") != "solved" || !table[i].contains("avg_tether_force_N")) continue;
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
      l.x.push_back(x), l.y.push_back(table[i]["avg_tether_force_N"].get<double>() / 1e3);
    }
    for (auto& [k, l] : lines) f.series.push_back(l);
    if (!f.series.empty()) {
      try {
        write_plot_png(out / "results.png", f);
      } catch (const RunError& e) {
        fmt::print(stderr, "warning: {}\n", e.what());
      }
    }
  }
  if (!has_base) return;
  // Paper B Fig. 11: E against the CPU time per iteration, one series per varied key.
  PlotFigure f;
  f.title = "Accuracy against cost (paper B Fig. 11): E relative to the base case";
  f.xlabel = "CPU time per iteration on the final NLP [s]";
  f.ylabel = "E (Eq. 61) [%]";
  PlotSeries b{"base", {res[0].value("cpu_per_iter_s", 0.0)}, {0.0}, "markers"};
  f.series.push_back(b);
  for (const auto& k : keys) {
    PlotSeries p;
    p.label = k;
    p.style = "markers";
    for (std::size_t i = 1; i < cases.size(); ++i)
      if (cases[i].changes.size() == 1 && cases[i].changes[0].key == k && table[i]["E"].is_number())
        p.x.push_back(table[i].value("cpu_per_iter_s", 0.0)), p.y.push_back(100 * table[i]["E"].get<double>());
    if (!p.x.empty()) f.series.push_back(p);
  }
  try {
    write_plot_png(out / "tradeoff.png", f);
  } catch (const RunError& e) {
    fmt::print(stderr, "warning: {}\n", e.what());
  }
}

// Writes each case's scenario to DIR/cases/<n>/scenario.yaml (unless there)
// and loads it and constructs its components; throws one InputError naming
// every invalid case.
void validate_cases(const fs::path& file, const SweepFile& s, const std::vector<Case>& cases, const fs::path& out) {
  fs::create_directories(out / "cases");
  std::vector<std::string> errors;
  for (const auto& c : cases) {
    const fs::path d = case_dir(out, c);
    fs::create_directories(d);
    if (!fs::exists(d / "scenario.yaml")) write_file_atomically(d / "scenario.yaml", case_yaml(s.base, c));
    try {
      check_scenario(load_scenario(d / "scenario.yaml"));
    } catch (const InputError& e) {
      errors.push_back(fmt::format("case {} ({}): {}", c.index, c.label, e.what()));
    }
  }
  if (!errors.empty()) {
    std::string m = file.string() + ": " + std::to_string(errors.size()) + " case(s) are not valid scenarios";
    for (const auto& e : errors) m += "\n" + e;
    throw InputError(m);
  }
}

}  // namespace

bool is_sweep_file(const fs::path& file) {
  try {
    const YAML::Node root = YAML::Load(read_input_file(file));
    return root.IsMap() && root["vary"];
  } catch (const std::exception&) {
    return false;  // not readable: the scenario loader reports why
  }
}

int check_sweep(const fs::path& file) {
  const SweepFile s = read_sweep(file);
  std::vector<Case> cases = make_cases(s);
  const fs::path scratch = fs::temp_directory_path() / fmt::format("kitewake_check_{}", ::getpid());
  struct Cleanup {
    fs::path dir;
    ~Cleanup() {
      std::error_code ec;
      fs::remove_all(dir, ec);
    }
  } cleanup{scratch};
  validate_cases(file, s, cases, scratch);
  return static_cast<int>(cases.size());
}

void run_sweep(const fs::path& file, const fs::path& out, const SweepOptions& opt) {
  const SweepFile s = read_sweep(file);
  std::vector<Case> cases = make_cases(s);
  assign_neighbours(cases, s);
  // Validate every case's scenario before running any (bad keys: exit 2 now).
  validate_cases(file, s, cases, out);
  const int rank = std::max(0, env_int("OMPI_COMM_WORLD_RANK", "PMI_RANK"));
  const int size = std::max(1, env_int("OMPI_COMM_WORLD_SIZE", "PMI_SIZE"));
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  int workers = opt.workers > 0 ? opt.workers : s.workers > 0 ? s.workers : std::max(1, cores / size);
  // OpenMP threads per case: the rank's cores shared among the cases that can
  // run now (a warm-start chain may leave a single case running: it gets
  // every core instead of its share).
  const int rank_cores = std::max(1, cores / size);
  const int threads = std::max(1, rank_cores / workers);
  std::size_t done = 0;
  for (const auto& c : cases) done += finished(out, c);
  fmt::print("sweep {}: {} cases, {} finished before; rank {} of {}, {} worker(s), {} thread(s) each (more when "
             "fewer cases can run)\n",
             file.string(), cases.size(), done, rank, size, workers, threads);
  std::fflush(stdout);

  struct Running {
    const Case* c;
    std::chrono::steady_clock::time_point t0;
    int threads;
  };
  std::map<pid_t, Running> running;
  auto solved = [&](int i) {
    return i >= 0 && read_json(case_dir(out, cases[static_cast<std::size_t>(i)]) / "result.json").value("status", "") ==
                         "solved";
  };
  auto start = [&](const Case& c, int threads) {
    const fs::path d = case_dir(out, c);
    // Warm start from the neighbour if it solved (its solution.json), with the
    // homotopy as the fallback; otherwise the scenario as validated.
    if (solved(c.parent))
      write_file_atomically(d / "scenario.yaml",
                            case_yaml(s.base, c, fs::absolute(case_dir(out, cases[c.parent]) / "out" / "solution.json")));
    else
      write_file_atomically(d / "scenario.yaml", case_yaml(s.base, c));
    const pid_t parent = ::getpid();
    const pid_t pid = ::fork();
    if (pid < 0) throw RunError("sweep: fork failed");
    if (pid == 0) {
      // A case dies with its sweep: if the sweep is killed (even with
      // SIGKILL, which it cannot catch), the kernel sends SIGTERM to the
      // child, so no optimize runs on orphaned. The check after it closes the
      // race with a parent that died before the request was made.
      ::prctl(PR_SET_PDEATHSIG, SIGTERM);
      if (::getppid() != parent) ::_exit(128 + SIGTERM);
      const std::string log = (d / "log.txt").string();
      const int fd = ::open(log.c_str(), O_CREAT | O_TRUNC | O_WRONLY, 0644);
      if (fd >= 0) ::dup2(fd, 1), ::dup2(fd, 2), ::close(fd);
      const std::string t = std::to_string(threads);
      ::setenv("OMP_NUM_THREADS", t.c_str(), 1);
      ::setenv("OPENBLAS_NUM_THREADS", t.c_str(), 1);
      // The child is not an MPI rank of its own.
      for (const char* v : {"OMPI_COMM_WORLD_RANK", "OMPI_COMM_WORLD_SIZE", "PMI_RANK", "PMI_SIZE"}) ::unsetenv(v);
      const std::string exe = opt.executable.string(), scen = (d / "scenario.yaml").string(), o = (d / "out").string();
      const char* argv[] = {exe.c_str(), "optimize", scen.c_str(), "--out", o.c_str(), nullptr};
      ::execv(exe.c_str(), const_cast<char* const*>(argv));
      ::_exit(127);
    }
    running[pid] = {&c, std::chrono::steady_clock::now(), threads};
  };
  auto wait_one = [&] {
    int st = 0;
    const pid_t pid = ::waitpid(-1, &st, 0);
    if (pid <= 0) return;
    const auto it = running.find(pid);
    if (it == running.end()) return;
    const int code = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + (WIFSIGNALED(st) ? WTERMSIG(st) : 0);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - it->second.t0).count();
    record(out, *it->second.c, code, wall);
    ++done;
    const auto r = read_json(case_dir(out, *it->second.c) / "result.json");
    fmt::print("[{}/{}] case {} ({}): {} in {:.1f} s\n", done, cases.size(), it->second.c->index, it->second.c->label,
               r.value("status", "?"), wall);
    std::fflush(stdout);
    running.erase(it);
  };
  // This rank's share first (every size-th case), then whatever is left
  // unclaimed; a case whose neighbour has not finished waits for it.
  std::vector<const Case*> order;
  for (int pass = 0; pass < 2; ++pass)
    for (const auto& c : cases)
      if ((c.index % size == rank) == (pass == 0)) order.push_back(&c);
  auto ready = [&](const Case& c) {
    return !finished(out, c) &&
           (c.parent < 0 || finished(out, cases[static_cast<std::size_t>(c.parent)]));
  };
  while (true) {
    bool waiting = false;
    for (std::size_t k = 0; k < order.size(); ++k) {
      const Case* c = order[k];
      if (finished(out, *c)) continue;
      if (!ready(*c)) {
        waiting = true;
        continue;
      }
      if (!claim(out, *c)) continue;
      if (finished(out, *c)) {  // finished between the check and the claim
        fs::remove(case_dir(out, *c) / "claim");
        continue;
      }
      while (static_cast<int>(running.size()) >= workers) wait_one();
      int used = 0, can_start = 0;
      for (const auto& [pid, r] : running) used += r.threads;
      for (std::size_t j = k; j < order.size(); ++j)
        can_start += ready(*order[j]) && !fs::exists(case_dir(out, *order[j]) / "claim");
      can_start = std::min(std::max(1, can_start + 1), workers - static_cast<int>(running.size()));
      start(*c, std::max(1, (rank_cores - used) / std::max(1, can_start)));
    }
    if (!waiting) break;
    if (!running.empty()) wait_one();
    else std::this_thread::sleep_for(std::chrono::milliseconds(200));  // a neighbour runs elsewhere
  }
  while (!running.empty()) wait_one();
  bool all = true;
  for (const auto& c : cases) all = all && finished(out, c);
  if (all) {
    write_tables(out, s, cases);
    fmt::print("sweep {}: all {} cases finished; wrote {}\n", file.string(), cases.size(), (out / "results.csv").string());
  } else {
    fmt::print("sweep {}: this process is done; other processes still hold cases (the last one writes the table)\n",
               file.string());
  }
  std::size_t failed = 0;
  for (const auto& c : cases)
    if (finished(out, c) && read_json(case_dir(out, c) / "result.json").value("status", "") != "solved") ++failed;
  if (failed > 0) throw RunError(fmt::format("sweep: {} of {} cases did not solve (see results.csv)", failed, cases.size()));
}

}  // namespace kitewake
