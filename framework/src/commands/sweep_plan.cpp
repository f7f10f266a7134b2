#include "sweep_plan.hpp"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <optional>
#include <sstream>

#include "kitewake/commands/command_table.hpp"
#include "kitewake/core/error.hpp"
#include "kitewake/io/input_file.hpp"

namespace fs = std::filesystem;

namespace kitewake {

namespace {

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

}  // namespace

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


}  // namespace kitewake
