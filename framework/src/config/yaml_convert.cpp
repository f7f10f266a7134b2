// Validator::convert: a YAML node into a Value of the declared type, or an
// error at the node's place (file:line:col) and nothing.
#include <fmt/format.h>

#include "kitewake/core/text.hpp"
#include "yaml_scalars.hpp"
#include "yaml_validator.hpp"

namespace kitewake {

using namespace yaml_scalars;

std::optional<Value> Validator::convert(const ParamDecl& d, const YAML::Node& n, const std::string& path) {
  auto bad = [&](const std::string& expected) -> std::optional<Value> {
    error(where(n), path, "expected " + expected + ", got " + shape(n));
    return std::nullopt;
  };
  switch (d.type) {
    case ParamType::boolean:
      if (auto b = boolean(n)) return Value{*b};
      return bad("true or false");
    case ParamType::integer:
      if (auto i = integer(n)) return Value{*i};
      return bad("an integer");
    case ParamType::real:
      if (auto x = real(n)) return Value{*x};
      return bad("a real number");
    case ParamType::string:
    case ParamType::enumeration:
      if (n.IsScalar()) return Value{n.Scalar()};
      return bad(d.type == ParamType::string ? "a string" : "one of: " + join(d.choices));
    case ParamType::real_vector:
      if (!n.IsSequence()) return bad("a list of real numbers like [1, 2, 3]");
      return real_list(n, path);
    case ParamType::string_vector:
      if (!n.IsSequence()) return bad("a list of strings");
      return string_list(n, path);
    case ParamType::options:
      if (!n.IsMap()) return bad("a map of options");
      return options(n, path);
    case ParamType::value_lists:
      if (!n.IsMap()) return bad("a map of names to lists of values");
      return value_lists(n, path);
    case ParamType::section: {
      if (!n.IsMap()) return bad("a map");
      auto params = std::make_shared<Parameters>();
      map(n, *d.section_spec, path, *params, false);
      return Value{ComponentConfig{"", params, where(n), path, ""}};
    }
    case ParamType::component:
      if (!n.IsScalar() && !n.IsMap()) return bad("a plugin name or a map with 'type:'");
      return component(d, n, path);
  }
  return std::nullopt;
}

// Every element a real number (each bad one reported).
std::optional<Value> Validator::real_list(const YAML::Node& n, const std::string& path) {
  std::vector<double> xs;
  bool ok = true;
  for (std::size_t i = 0; i < n.size(); ++i) {
    if (auto x = real(n[i])) xs.push_back(*x);
    else {
      error(where(n[i]), fmt::format("{}[{}]", path, i), "expected a real number, got " + shape(n[i]));
      ok = false;
    }
  }
  if (!ok) return std::nullopt;
  return Value{std::move(xs)};
}

std::optional<Value> Validator::string_list(const YAML::Node& n, const std::string& path) {
  std::vector<std::string> xs;
  for (std::size_t i = 0; i < n.size(); ++i) {
    if (!n[i].IsScalar()) {
      error(where(n[i]), fmt::format("{}[{}]", path, i), "expected a string, got " + shape(n[i]));
      return std::nullopt;
    }
    xs.push_back(n[i].Scalar());
  }
  return Value{std::move(xs)};
}

// A map of scalar options, each typed by its text (boolean, integer, real, string).
std::optional<Value> Validator::options(const YAML::Node& n, const std::string& path) {
  OptionMap opts;
  for (auto it = n.begin(); it != n.end(); ++it) {
    const std::string k = it->first.Scalar();
    const YAML::Node v = it->second;
    if (!v.IsScalar()) {
      error(where(v), path + "." + k, "option values must be scalars");
      continue;
    }
    if (auto b = boolean(v)) opts.emplace_back(k, *b);
    else if (auto i = integer(v)) opts.emplace_back(k, *i);
    else if (auto x = real(v)) opts.emplace_back(k, *x);
    else opts.emplace_back(k, v.Scalar());
  }
  return Value{std::move(opts)};
}

std::optional<Value> Validator::value_lists(const YAML::Node& n, const std::string& path) {
  ValueLists lists;
  bool ok = true;
  for (auto it = n.begin(); it != n.end(); ++it) {
    const std::string k = it->first.Scalar();
    if (auto values = value_list(it->second, path + "." + k)) lists.emplace_back(k, std::move(*values));
    else ok = false;
  }
  if (!ok) return std::nullopt;
  return Value{std::move(lists)};
}

// One list of a value_lists map: scalars as written (`~` kept as its text:
// a sweep removes the key), or a range.
std::optional<std::vector<std::string>> Validator::value_list(const YAML::Node& n, const std::string& path) {
  std::vector<std::string> v;
  if (n.IsSequence()) {
    for (std::size_t i = 0; i < n.size(); ++i) {
      if (n[i].IsNull()) {
        v.push_back("~");
        continue;
      }
      if (!n[i].IsScalar()) {
        error(where(n[i]), fmt::format("{}[{}]", path, i), "values must be scalars (or ~)");
        return std::nullopt;
      }
      v.push_back(n[i].Scalar());
    }
  } else if (n.IsMap()) {
    auto range = value_range(n, path);
    if (!range) return std::nullopt;
    v = std::move(*range);
  } else {
    error(where(n), path, "give a list of values or a range {from, to, count}");
    return std::nullopt;
  }
  if (v.empty()) {
    error(where(n), path, "no values");
    return std::nullopt;
  }
  return v;
}

// A range {from, to, count} (evenly spaced, both ends in) or {from, to, step}.
std::optional<std::vector<std::string>> Validator::value_range(const YAML::Node& n, const std::string& path) {
  for (auto it = n.begin(); it != n.end(); ++it) {
    const std::string k = it->first.Scalar();
    if (k != "from" && k != "to" && k != "count" && k != "step") {
      error(where(it->first), path, "unknown key '" + k + "'" + did_you_mean(k, {"from", "to", "count", "step"}) +
                                        " (a range is {from, to, count} or {from, to, step})");
      return std::nullopt;
    }
  }
  const auto from_given = n["from"] ? real(n["from"]) : std::nullopt;
  const auto to_given = n["to"] ? real(n["to"]) : std::nullopt;
  if (!from_given || !to_given || (!n["count"] == !n["step"])) {
    error(where(n), path, "a range needs from and to (numbers) and one of count or step");
    return std::nullopt;
  }
  const double from = *from_given, to = *to_given;
  auto text = [](double x) { return fmt::format("{:.10g}", x); };
  std::vector<std::string> v;
  if (n["count"]) {
    const auto c = integer(n["count"]);
    if (!c || *c < 1) {
      error(where(n["count"]), path + ".count", "must be an integer of at least 1");
      return std::nullopt;
    }
    for (std::int64_t i = 0; i < *c; ++i)
      v.push_back(text(*c == 1 ? from : from + (to - from) * static_cast<double>(i) / static_cast<double>(*c - 1)));
  } else {
    const auto s = real(n["step"]);
    if (!s || !(*s > 0) || to < from) {
      error(where(n["step"]), path + ".step", "must be a number > 0, with to >= from");
      return std::nullopt;
    }
    for (int i = 0; from + i * *s <= to + 1e-9 * std::abs(*s); ++i) v.push_back(text(from + i * *s));
  }
  return v;
}

// A component slot: `wake: vortex_dipole`, or a map with `type:` and the
// plugin's own keys, validated against the plugin's spec.
std::optional<Value> Validator::component(const ParamDecl& d, const YAML::Node& n, const std::string& path) {
  std::string type;
  YAML::Node body;
  if (n.IsScalar()) {
    type = n.Scalar();
  } else {
    const YAML::Node t = n["type"];
    if (!t || !t.IsScalar() || t.Scalar().empty()) {
      error(where(n), path, fmt::format("missing 'type:' choosing the {} plugin", to_string(*d.kind)));
      return std::nullopt;
    }
    type = t.Scalar();
    body = n;
  }
  const ParameterSpec* sub = spec_of(type, d, n.IsMap() ? n["type"] : n, path);
  if (!sub) return std::nullopt;
  auto params = std::make_shared<Parameters>();
  map(body, *sub, path, *params, true);
  return Value{ComponentConfig{type, params, where(n), path, registry_.find(type)->descriptor.interface_name}};
}

}  // namespace kitewake
