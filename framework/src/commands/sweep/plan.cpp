#include "plan.hpp"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <optional>
#include <sstream>

#include "kitewake/config/scenario_schema.hpp"
#include "kitewake/params/bound_spec.hpp"
#include "kitewake/core/error.hpp"
#include "kitewake/config/yaml_config.hpp"
#include "kitewake/io/input_file.hpp"
#include "kitewake/plugin/registry.hpp"

namespace fs = std::filesystem;

namespace kitewake {

namespace {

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

namespace {
// Each key of a sweep file declared once, with the SweepFile field it fills.
const BoundSpec<SweepFile>& binding() {
  static const BoundSpec<SweepFile> b = [] {
    using S = SweepFile;
    using Why = std::optional<std::string>;
    BoundSpec<S> b("A sweep file: a base scenario and the keys to vary; `kitewake sweep` runs `optimize` on each case.");
    b.required_string("base", [](S& s) -> fs::path& { return s.base; },
                      "The scenario file to vary (relative to this file).", "scenario.yaml")
        .relative_to_file();
    b.enumeration("mode", &S::mode, {"one_at_a_time", "cartesian", "paired"},
                  "one_at_a_time: each value of each key alone, the others at the base's; cartesian: every "
                  "combination (the last key varying fastest); paired: case k takes the k-th value of every key "
                  "(lists of one length; e.g. another wake model with its own settings).");
    b.boolean("include_base", &S::include_base, "one_at_a_time, paired: run the base scenario itself as case 0.");
    b.string_vector("labels", &S::labels, "paired: a short name per case for the tables and plots (default: its changes).");
    b.integer("workers", &S::workers, "Local worker processes (0: the cores, divided among MPI ranks; --workers overrides).")
        .at_least(0);
    b.enumeration("warm_start", &S::warm_start, {"neighbour", "tangent", "none"},
                  "neighbour: start each case from its neighbouring case's solution; tangent: the same plus the "
                  "first-order step along the key they differ in, where it is a setting the components carry as a "
                  "parameter (from the neighbour's sensitivities, no further than its active set holds); none: every "
                  "case from the homotopy (the homotopy is the fallback of the other two).");
    b.real("rank_timeout", &S::rank_timeout, "s",
           "Under MPI: a rank that sends no heartbeat for this long counts as lost (its host or process died); its "
           "case is re-queued once on another rank.")
        .above(0);
    b.choice("figure_error", &S::figure_error_force_and_period, "force_and_period", "theta",
             "The E of tradeoff.png (paper B Fig. 11): Eq. 61 over the force and the design parameters theta of "
             "Eq. 6, or over the force and the period T alone, the reading that reproduces the paper's 145 % for "
             "NI from its Table 4. results.csv has both (E, E_force_period).");
    b.required_value_lists("vary", &S::vary,
                           "Dotted scenario keys (e.g. dynamics.wind_speed, optimize.intervals, wake), each with a list "
                           "of values or a range {from, to, count} / {from, to, step}; a value ~ removes the key "
                           "from the case (e.g. convection beside a steady wake).",
                           ValueLists{{"dynamics.wind_speed", {"10", "12"}}});
    b.rule({"vary", "mode"}, [](const S& s) -> Why {
      if (s.mode != "paired") return std::nullopt;
      for (const auto& [k, vals] : s.vary)
        if (vals.size() != s.vary.front().second.size())
          return fmt::format("paired: every key needs as many values ({} has {}, {} has {})", s.vary.front().first,
                             s.vary.front().second.size(), k, vals.size());
      return std::nullopt;
    });
    b.rule({"labels", "vary"}, [](const S& s) -> Why {
      if (s.labels.empty()) return std::nullopt;
      if (s.mode != "paired") return "only with mode: paired";
      if (s.labels.size() != s.vary.front().second.size())
        return fmt::format("{} labels for {} cases", s.labels.size(), s.vary.front().second.size());
      return std::nullopt;
    });
    return b;
  }();
  return b;
}
}  // namespace

const ParameterSpec& sweep_spec() { return binding().spec(); }

SweepFile read_sweep(const fs::path& file) {
  // Validated like every other file (unknown keys, types, ranges, file:line:col).
  const PluginRegistry no_plugins;
  return binding().read(load_yaml_file(file, sweep_spec(), no_plugins));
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
  } else if (s.mode == "paired") {
    if (s.include_base) cases.push_back({0, {}, "base"});
    for (std::size_t i = 0; i < s.vary.front().second.size(); ++i) {
      Case c;
      for (const auto& [k, vals] : s.vary) c.changes.push_back({k, vals[i]});
      if (!s.labels.empty()) c.label = s.labels[i];
      cases.push_back(std::move(c));
    }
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
// No neighbour across optimize.induction (warm_start_across).
namespace {
// A neighbour across optimize.induction never serves: the no-induction NLP
// has none of the wake's variables and the wake NLP's rows are not its rows,
// so the warm start falls back to the homotopy, after waiting for the
// neighbour to finish (the power curve's first wake case: 2 s of the
// sweep's critical path). Such a case runs the homotopy at once.
bool warm_start_across(const std::string& key) { return key != "optimize.induction"; }
}  // namespace

void assign_neighbours(std::vector<Case>& cases, const SweepFile& s) {
  if (!s.warm_starts()) return;
  if (s.mode == "cartesian") {
    std::vector<std::size_t> radix;
    for (const auto& [k, v] : s.vary) radix.push_back(v.size());
    for (auto& c : cases) {
      std::vector<std::size_t> digit(radix.size());
      std::size_t r = static_cast<std::size_t>(c.index);
      for (std::size_t j = radix.size(); j-- > 0;) digit[j] = r % radix[j], r /= radix[j];
      std::size_t j = 0;
      while (j < radix.size() && digit[j] == 0) ++j;
      if (j == radix.size() || !warm_start_across(s.vary[j].first)) continue;
      --digit[j];
      std::size_t p = 0;
      for (std::size_t k = 0; k < radix.size(); ++k) p = p * radix[k] + digit[k];
      c.parent = static_cast<int>(p);
    }
    return;
  }
  if (s.mode == "paired") {  // each case from the base, or from the case before it
    for (auto& c : cases)
      if (c.index > 0) c.parent = s.include_base ? 0 : c.index - 1;
    return;
  }
  const Scenario base = load_scenario(s.base);
  for (auto& c : cases) {
    if (c.changes.empty() || !warm_start_across(c.changes[0].key)) continue;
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


std::optional<std::pair<std::string, double>> single_step(const Case& from, const Case& to, const Parameters& base) {
  std::vector<std::string> keys;
  for (const Case* c : {&from, &to})
    for (const auto& ch : c->changes)
      if (std::find(keys.begin(), keys.end(), ch.key) == keys.end()) keys.push_back(ch.key);
  // A case's value at a key: its change's text, else the base's number.
  auto text = [](const Case& c, const std::string& key) -> std::optional<std::string> {
    for (const auto& ch : c.changes)
      if (ch.key == key) return ch.value;
    return std::nullopt;
  };
  auto value = [&](const Case& c, const std::string& key) -> std::optional<double> {
    if (const auto t = text(c, key)) return number(*t);
    return base_number(base, key);
  };
  std::optional<std::pair<std::string, double>> step;
  for (const auto& k : keys) {
    const auto ta = text(from, k), tb = text(to, k);
    if (ta && tb && *ta == *tb) continue;  // the same value (a number or not)
    const auto a = value(from, k), b = value(to, k);
    if (!a || !b) return std::nullopt;  // differs, and not as numbers
    if (*a == *b) continue;
    if (step) return std::nullopt;  // more than one key differs
    step = std::pair{k, *b - *a};
  }
  return step;
}

}  // namespace kitewake
