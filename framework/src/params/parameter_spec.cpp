#include "kitewake/params/parameter_spec.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <set>
#include <tuple>

#include "kitewake/core/text.hpp"

namespace kitewake {

std::string_view to_string(ParamType t) {
  switch (t) {
    case ParamType::boolean: return "bool";
    case ParamType::integer: return "int";
    case ParamType::real: return "real";
    case ParamType::string: return "string";
    case ParamType::real_vector: return "real list";
    case ParamType::string_vector: return "string list";
    case ParamType::enumeration: return "enum";
    case ParamType::component: return "component";
    case ParamType::options: return "options";
    case ParamType::value_lists: return "named lists";
    case ParamType::section: return "section";
  }
  return "?";
}

namespace {
std::string bound_text(double x) {
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  return fmt::format("{}", x);
}
}  // namespace

std::string ParamDecl::range_text() const {
  if (std::isinf(min) && std::isinf(max)) return "";
  return fmt::format("{}{}, {}{}", (min_exclusive || std::isinf(min)) ? "(" : "[", bound_text(min),
                     bound_text(max), (max_exclusive || std::isinf(max)) ? ")" : "]");
}

ParamDecl& ParameterSpec::add(ParamDecl decl) {
  entries_.push_back(std::move(decl));
  return entries_.back();
}

namespace {
ParamDecl decl(std::string name, ParamType type, std::string doc) {
  ParamDecl d;
  d.name = std::move(name);
  d.type = type;
  d.doc = std::move(doc);
  return d;
}
}  // namespace

ParamDecl& ParameterSpec::boolean(std::string name, bool fallback, std::string doc) {
  return add(decl(std::move(name), ParamType::boolean, std::move(doc))).with_default(fallback);
}
ParamDecl& ParameterSpec::integer(std::string name, std::int64_t fallback, std::string doc) {
  return add(decl(std::move(name), ParamType::integer, std::move(doc))).with_unit("1").with_default(fallback);
}
ParamDecl& ParameterSpec::real(std::string name, double fallback, std::string unit, std::string doc) {
  return add(decl(std::move(name), ParamType::real, std::move(doc))).with_unit(std::move(unit)).with_default(fallback);
}
ParamDecl& ParameterSpec::required_real(std::string name, std::string unit, std::string doc,
                                        double example) {
  return add(decl(std::move(name), ParamType::real, std::move(doc))).with_unit(std::move(unit)).with_example(example);
}
ParamDecl& ParameterSpec::age(std::string name, double fallback, std::string doc) {
  ParamDecl& d = real(std::move(name), fallback, kElementAgeUnit, std::move(doc));
  d.element_age = true;
  return d;
}
ParamDecl& ParameterSpec::string(std::string name, std::string fallback, std::string doc) {
  return add(decl(std::move(name), ParamType::string, std::move(doc))).with_default(std::move(fallback));
}
ParamDecl& ParameterSpec::real_vector(std::string name, std::vector<double> fallback,
                                      std::string unit, std::string doc) {
  return add(decl(std::move(name), ParamType::real_vector, std::move(doc)))
      .with_unit(std::move(unit))
      .with_default(std::move(fallback));
}
ParamDecl& ParameterSpec::string_vector(std::string name, std::vector<std::string> fallback,
                                        std::string doc) {
  return add(decl(std::move(name), ParamType::string_vector, std::move(doc))).with_default(std::move(fallback));
}
ParamDecl& ParameterSpec::enumeration(std::string name, std::vector<std::string> choices,
                                      std::string fallback, std::string doc) {
  ParamDecl& d = add(decl(std::move(name), ParamType::enumeration, std::move(doc))).with_default(std::move(fallback));
  d.choices = std::move(choices);
  return d;
}
ParamDecl& ParameterSpec::component(std::string name, ComponentKind kind, std::string fallback_type,
                                    std::string doc) {
  ComponentConfig c;
  c.type = std::move(fallback_type);
  ParamDecl& d = add(decl(std::move(name), ParamType::component, std::move(doc))).with_default(std::move(c));
  d.kind = kind;
  return d;
}
ParamDecl& ParameterSpec::required_value_lists(std::string name, std::string doc, ValueLists example) {
  return add(decl(std::move(name), ParamType::value_lists, std::move(doc))).with_example(std::move(example));
}
ParamDecl& ParameterSpec::options(std::string name, std::string doc) {
  return add(decl(std::move(name), ParamType::options, std::move(doc))).with_default(OptionMap{});
}
ParamDecl& ParameterSpec::section(std::string name, ParameterSpec spec, std::string doc) {
  ParamDecl& d = add(decl(std::move(name), ParamType::section, std::move(doc))).with_default(ComponentConfig{});
  d.section_spec = std::make_shared<const ParameterSpec>(std::move(spec));
  return d;
}

const ParamDecl* ParameterSpec::find(std::string_view name) const {
  for (const auto& e : entries_)
    if (e.name == name) return &e;
  return nullptr;
}

std::vector<std::string> ParameterSpec::names() const {
  std::vector<std::string> out;
  for (const auto& e : entries_) out.push_back(e.name);
  return out;
}

namespace {
bool is_identifier(const std::string& s) {
  if (s.empty() || !std::islower(static_cast<unsigned char>(s[0]))) return false;
  return std::all_of(s.begin(), s.end(), [](char c) {
    return std::islower(static_cast<unsigned char>(c)) || std::isdigit(static_cast<unsigned char>(c)) ||
           c == '_';
  });
}

bool in_range(const ParamDecl& d, double x) {
  if (std::isnan(x)) return false;
  if (d.min_exclusive ? !(x > d.min) : !(x >= d.min)) return false;
  if (d.max_exclusive ? !(x < d.max) : !(x <= d.max)) return false;
  return true;
}

std::string out_of_range(const ParamDecl& d, double x) {
  return fmt::format("{} is out of range {}", bound_text(x), d.range_text());
}
}  // namespace

std::optional<std::string> check_value(const ParamDecl& d, const Value& v) {
  switch (d.type) {
    case ParamType::boolean:
      if (!std::holds_alternative<bool>(v)) return "expected a bool (true or false)";
      return std::nullopt;
    case ParamType::integer: {
      const auto* i = std::get_if<std::int64_t>(&v);
      if (!i) return "expected an integer";
      if (!in_range(d, static_cast<double>(*i))) return out_of_range(d, static_cast<double>(*i));
      return std::nullopt;
    }
    case ParamType::real: {
      double x;
      if (const auto* r = std::get_if<double>(&v)) x = *r;
      else if (const auto* i = std::get_if<std::int64_t>(&v)) x = static_cast<double>(*i);
      else return "expected a real number";
      if (std::isnan(x)) return "NaN is not a valid value";
      if (!in_range(d, x)) return out_of_range(d, x);
      return std::nullopt;
    }
    case ParamType::string:
      if (!std::holds_alternative<std::string>(v)) return "expected a string";
      return std::nullopt;
    case ParamType::real_vector: {
      const auto* xs = std::get_if<std::vector<double>>(&v);
      if (!xs) return "expected a list of real numbers";
      if (d.size && xs->size() != *d.size)
        return fmt::format("expected {} values, got {}", *d.size, xs->size());
      for (std::size_t i = 0; i < xs->size(); ++i)
        if (!in_range(d, (*xs)[i])) return fmt::format("element {}: {}", i, out_of_range(d, (*xs)[i]));
      return std::nullopt;
    }
    case ParamType::string_vector:
      if (!std::holds_alternative<std::vector<std::string>>(v)) return "expected a list of strings";
      return std::nullopt;
    case ParamType::enumeration: {
      const auto* s = std::get_if<std::string>(&v);
      if (!s) return "expected one of: " + join(d.choices);
      if (std::find(d.choices.begin(), d.choices.end(), *s) == d.choices.end())
        return "'" + *s + "' is not one of: " + join(d.choices) + did_you_mean(*s, d.choices);
      return std::nullopt;
    }
    case ParamType::component:
    case ParamType::section:
      if (!std::holds_alternative<ComponentConfig>(v)) return "expected a map";
      return std::nullopt;
    case ParamType::value_lists: {
      const auto* lists = std::get_if<ValueLists>(&v);
      if (!lists) return "expected a map of names to lists of values";
      if (lists->empty()) return "no names given";
      for (const auto& [name, values] : *lists)
        if (values.empty()) return name + ": no values";
      return std::nullopt;
    }
    case ParamType::options:
      if (!std::holds_alternative<OptionMap>(v)) return "expected a map of options";
      return std::nullopt;
  }
  return "unknown parameter type";
}

ParameterSpec& ParameterSpec::rule(std::vector<std::string> keys,
                                   std::function<std::optional<std::string>(const Parameters&)> check) {
  rules_.push_back({std::move(keys), std::move(check)});
  return *this;
}

std::vector<std::string> ParameterSpec::problems() const {
  std::vector<std::string> out;
  for (std::size_t r = 0; r < rules_.size(); ++r) {
    if (rules_[r].keys.empty() || !rules_[r].check)
      out.push_back("rule " + std::to_string(r + 1) + ": needs its keys and a check");
    for (const auto& k : rules_[r].keys)
      if (!find(k)) out.push_back("rule " + std::to_string(r + 1) + ": '" + k + "' is not a parameter");
  }
  for (const auto& d : entries_)
    for (const auto& [what, key, values] : {std::tuple{"required_when", &d.when_key, &d.when_values},
                                           std::tuple{"only_when", &d.only_key, &d.only_values}}) {
      if (key->empty()) continue;
      const ParamDecl* w = find(*key);
      if (!w || w->type != ParamType::enumeration) {
        out.push_back("parameter '" + d.name + "': " + what + " names '" + *key + "', not an enumeration of this map");
        continue;
      }
      for (const auto& v : *values)
        if (std::find(w->choices.begin(), w->choices.end(), v) == w->choices.end())
          out.push_back("parameter '" + d.name + "': " + what + " " + *key + " = '" + v + "', not one of its choices");
    }
  std::set<std::string> seen;
  for (const auto& d : entries_) {
    const std::string who = "parameter '" + d.name + "'";
    if (!is_identifier(d.name)) out.push_back(who + ": name is not a lower_snake_case identifier");
    if (d.name == "type") out.push_back(who + ": 'type' is reserved for choosing the plugin");
    if (!seen.insert(d.name).second) out.push_back(who + ": declared twice");
    if (d.doc.empty()) out.push_back(who + ": no doc");
    if ((d.type == ParamType::real || d.type == ParamType::real_vector) && d.unit.empty())
      out.push_back(who + ": a real needs a unit (\"1\" if dimensionless)");
    if (d.min > d.max) out.push_back(who + ": empty range " + d.range_text());
    if (d.type == ParamType::enumeration && d.choices.empty()) out.push_back(who + ": enum without choices");
    if (d.type == ParamType::component && !d.kind) out.push_back(who + ": component without a kind");
    if (d.type == ParamType::section && !d.section_spec) out.push_back(who + ": section without a spec");
    if (d.required() && !d.example && d.type != ParamType::component)
      out.push_back(who + ": required but has no example value");
    for (const auto* v : {d.default_value ? &*d.default_value : nullptr, d.example ? &*d.example : nullptr}) {
      if (!v) continue;
      if (auto why = check_value(d, *v)) out.push_back(who + ": default or example invalid: " + *why);
    }
    if (d.section_spec)
      for (const auto& p : d.section_spec->problems()) out.push_back(d.name + "." + p);
  }
  return out;
}

}  // namespace kitewake
