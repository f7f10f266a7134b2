#pragma once
// A parameter spec bound to the fields of a settings struct (Drake's lesson:
// the struct is its own schema). Each setting is declared once, with the field
// it fills: its default is that field's value in a default-constructed T, and
// read() fills a T from validated Parameters. Rules across settings are
// written on the struct (rule()) and run by the YAML loader with the keys'
// file:line:col, so `kitewake check` reports them.
//
//   BoundSpec<Settings> b("...");
//   b.integer("intervals", &Settings::intervals, "Collocation intervals N.").at_least(1);
//   b.real("period_min", [](Settings& s) -> double& { return s.ocp.period_min; }, "s", "...");
//   b.rule({"period_min", "period_max"}, [](const Settings& s) -> std::optional<std::string> { ... });

#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "kitewake/params/parameter_spec.hpp"
#include "kitewake/params/value.hpp"

namespace kitewake {

template <class T>
class BoundSpec {
 public:
  explicit BoundSpec(std::string summary) : spec_(std::move(summary)) {}

  // `field`: a pointer to a member of T, or a callable T& -> the field&.
  template <class F>
  ParamDecl& real(std::string name, F field, std::string unit, std::string doc) {
    bind(name, field, [](const Parameters& p, const std::string& n) { return p.get_real(n); });
    return spec_.real(std::move(name), get(defaults_, field), std::move(unit), std::move(doc));
  }
  // A real the file must give (no default); `example` is shown in the docs.
  template <class F>
  ParamDecl& required_real(std::string name, F field, std::string unit, std::string doc, double example) {
    bind(name, field, [](const Parameters& p, const std::string& n) { return p.get_real(n); });
    return spec_.required_real(std::move(name), std::move(unit), std::move(doc), example);
  }
  template <class F>
  ParamDecl& integer(std::string name, F field, std::string doc) {
    bind(name, field, [](const Parameters& p, const std::string& n) { return static_cast<int>(p.get_int(n)); });
    return spec_.integer(std::move(name), get(defaults_, field), std::move(doc));
  }
  template <class F>
  ParamDecl& boolean(std::string name, F field, std::string doc) {
    bind(name, field, [](const Parameters& p, const std::string& n) { return p.get_bool(n); });
    return spec_.boolean(std::move(name), get(defaults_, field), std::move(doc));
  }
  template <class F>
  ParamDecl& string(std::string name, F field, std::string doc) {
    bind(name, field, [](const Parameters& p, const std::string& n) { return p.get_string(n); });
    return spec_.string(std::move(name), get(defaults_, field), std::move(doc));
  }
  // A string the file must give (no default); `example` is shown in the docs.
  template <class F>
  ParamDecl& required_string(std::string name, F field, std::string doc, std::string example) {
    bind(name, field, [](const Parameters& p, const std::string& n) { return p.get_string(n); });
    ParamDecl d;
    d.name = std::move(name);
    d.type = ParamType::string;
    d.doc = std::move(doc);
    return spec_.add(std::move(d)).with_example(std::move(example));
  }
  // Value lists the file must give (ValueLists: name -> values as written).
  template <class F>
  ParamDecl& required_value_lists(std::string name, F field, std::string doc, ValueLists example) {
    bind(name, field, [](const Parameters& p, const std::string& n) { return p.get_value_lists(n); });
    return spec_.required_value_lists(std::move(name), std::move(doc), std::move(example));
  }
  // A two-way choice kept as a bool in T: `if_true` sets it, `if_false` clears it.
  template <class F>
  ParamDecl& choice(std::string name, F field, std::string if_true, std::string if_false, std::string doc) {
    bind(name, field, [t = if_true](const Parameters& p, const std::string& n) { return p.get_string(n) == t; });
    const std::string fallback = get(defaults_, field) ? if_true : if_false;
    return spec_.enumeration(std::move(name), {std::move(if_true), std::move(if_false)}, fallback, std::move(doc));
  }
  template <class F>
  ParamDecl& enumeration(std::string name, F field, std::vector<std::string> choices, std::string doc) {
    bind(name, field, [](const Parameters& p, const std::string& n) { return p.get_string(n); });
    return spec_.enumeration(std::move(name), std::move(choices), get(defaults_, field), std::move(doc));
  }
  // A map of free keys (e.g. initial values by state name); the consumer checks its keys.
  template <class F>
  ParamDecl& options(std::string name, F field, std::string doc) {
    bind(name, field, [](const Parameters& p, const std::string& n) { return p.get_options(n); });
    return spec_.options(std::move(name), std::move(doc));
  }
  template <class F>
  ParamDecl& real_vector(std::string name, F field, std::string unit, std::string doc) {
    bind(name, field, [](const Parameters& p, const std::string& n) { return p.get_real_vector(n); });
    return spec_.real_vector(std::move(name), get(defaults_, field), std::move(unit), std::move(doc));
  }
  template <class F>
  ParamDecl& string_vector(std::string name, F field, std::string doc) {
    bind(name, field, [](const Parameters& p, const std::string& n) { return p.get_string_vector(n); });
    return spec_.string_vector(std::move(name), get(defaults_, field), std::move(doc));
  }

  // A rule across settings, on the filled struct: the reason it fails, or nothing.
  BoundSpec& rule(std::vector<std::string> keys, std::function<std::optional<std::string>(const T&)> check) {
    spec_.rule(std::move(keys), [this, check = std::move(check)](const Parameters& p) { return check(read(p)); });
    return *this;
  }

  // The same, for a rule that also asks which keys the file gives (Parameters::given).
  BoundSpec& rule(std::vector<std::string> keys,
                  std::function<std::optional<std::string>(const T&, const Parameters&)> check) {
    spec_.rule(std::move(keys), [this, check = std::move(check)](const Parameters& p) { return check(read(p), p); });
    return *this;
  }

  const ParameterSpec& spec() const { return spec_; }
  T read(const Parameters& p) const {
    T t{};
    for (const auto& r : readers_) r(p, t);
    return t;
  }

 private:
  template <class F>
  static decltype(auto) get(T& t, F field) {
    return std::invoke(field, t);
  }
  template <class F, class Read>
  void bind(const std::string& name, F field, Read read_value) {
    readers_.push_back([name, field, read_value](const Parameters& p, T& t) { std::invoke(field, t) = read_value(p, name); });
  }

  T defaults_{};
  ParameterSpec spec_;
  std::vector<std::function<void(const Parameters&, T&)>> readers_;
};

}  // namespace kitewake
