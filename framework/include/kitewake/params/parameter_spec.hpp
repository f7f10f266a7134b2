#pragma once
// The declaration of a component's parameters, in one place (MOOSE's
// validParams, CasADi's options table): name, type, unit, default, range and
// doc. The framework validates a config against it before the component is
// constructed, and the same spec generates `kitewake describe` and
// docs/plugins/NAME.md.

#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "kitewake/core/export.hpp"
#include "kitewake/core/kind.hpp"
#include "kitewake/params/value.hpp"

namespace kitewake {

enum class ParamType {
  boolean,
  integer,
  real,
  string,
  real_vector,    // a list of reals; optionally of a fixed size
  string_vector,  // a list of strings (e.g. search paths)
  enumeration,    // one string of a fixed set
  component,      // a nested component of a given kind, chosen with `type:`
  options,        // a free map of scalar options handed to a third-party library
                  // that checks the names itself (e.g. Ipopt options)
  section,        // a nested map with a fixed spec of its own (a command's settings)
  value_lists,    // a map of names to lists of values, each a list of scalars or a
                  // range {from, to, count} / {from, to, step} (a sweep's `vary`)
};

KITEWAKE_API std::string_view to_string(ParamType t);

// The unit shown for element-age parameters: seconds, or periods T in optimize.
inline constexpr const char* kElementAgeUnit = "s or T";

class ParameterSpec;
class Parameters;

// A rule across keys (MOOSE's paramError): checked by the YAML loader once
// every key of the map has a valid value, reported at the first of `keys`
// the file gives (else at the map), so `kitewake check` finds it.
struct SpecRule {
  std::vector<std::string> keys;  // the keys it is about; the message is placed at the first given
  std::function<std::optional<std::string>(const Parameters&)> check;  // the reason it fails, or nothing
};

struct KITEWAKE_API ParamDecl {
  std::string name;
  ParamType type = ParamType::real;
  std::string unit;  // SI unit, "1" for dimensionless, empty where units do not apply
  std::string doc;
  std::optional<Value> default_value;  // none: the key is required
  std::optional<Value> example;        // for required keys: a valid value for the docs and tests
  // Range for integer, real and real_vector (element-wise).
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_exclusive = false;
  bool max_exclusive = false;
  std::optional<std::size_t> size;          // real_vector: exact length
  std::vector<std::string> choices;         // enumeration
  std::optional<ComponentKind> kind;        // component
  std::shared_ptr<const ParameterSpec> section_spec;  // section
  // A wake element's age threshold (ParameterSpec::age): read on the
  // consumer's clock, seconds in simulate and probe, periods T in optimize.
  bool element_age = false;
  // Required only when the enumeration `when_key` of the same map has one of
  // `when_values` (e.g. `mode`: a mode selects the keys it needs, as `type:`
  // selects a plugin's); otherwise the default stands.
  std::string when_key;
  std::vector<std::string> when_values;
  // Meaningful only when the enumeration `only_key` has one of `only_values`:
  // the key of one mode given in another is an error (the mode selects a
  // sub-spec), not silently ignored.
  std::string only_key;
  std::vector<std::string> only_values;
  // A string that names a file relative to the file it is written in: the
  // loader stores it absolute, so every consumer (and a scenario derived and
  // written elsewhere: a sweep case, a replay) finds the same file.
  bool file_path = false;

  bool required() const { return !default_value.has_value(); }
  // A human-readable range, e.g. "(0, inf)" or "[1, 10]"; empty if unbounded.
  std::string range_text() const;

  // Fluent setters, so a declaration reads as one statement.
  ParamDecl& with_unit(std::string u) { unit = std::move(u); return *this; }
  ParamDecl& with_doc(std::string d) { doc = std::move(d); return *this; }
  ParamDecl& with_default(Value v) { default_value = std::move(v); return *this; }
  ParamDecl& with_example(Value v) { example = std::move(v); return *this; }
  ParamDecl& at_least(double v) { min = v; min_exclusive = false; return *this; }
  ParamDecl& above(double v) { min = v; min_exclusive = true; return *this; }
  ParamDecl& at_most(double v) { max = v; max_exclusive = false; return *this; }
  ParamDecl& below(double v) { max = v; max_exclusive = true; return *this; }
  ParamDecl& of_size(std::size_t n) { size = n; return *this; }
  ParamDecl& relative_to_file() { file_path = true; return *this; }
  ParamDecl& required_when(std::string key, std::vector<std::string> values) {
    when_key = std::move(key), when_values = std::move(values);
    return *this;
  }
  ParamDecl& only_when(std::string key, std::vector<std::string> values) {
    only_key = std::move(key), only_values = std::move(values);
    return *this;
  }
};

class KITEWAKE_API ParameterSpec {
 public:
  ParameterSpec() = default;
  explicit ParameterSpec(std::string summary) : summary_(std::move(summary)) {}

  // Declarations. Each returns the new entry for the fluent setters.
  ParamDecl& boolean(std::string name, bool fallback, std::string doc);
  ParamDecl& integer(std::string name, std::int64_t fallback, std::string doc);
  ParamDecl& real(std::string name, double fallback, std::string unit, std::string doc);
  ParamDecl& required_real(std::string name, std::string unit, std::string doc, double example);
  // A real that is compared with element ages (interfaces/wake_model.hpp,
  // ElementTag): its unit is the consumer's clock, shown as kElementAgeUnit;
  // an optimum's replay in `simulate` converts it from periods to seconds.
  ParamDecl& age(std::string name, double fallback, std::string doc);
  ParamDecl& string(std::string name, std::string fallback, std::string doc);
  ParamDecl& real_vector(std::string name, std::vector<double> fallback, std::string unit,
                         std::string doc);
  ParamDecl& string_vector(std::string name, std::vector<std::string> fallback, std::string doc);
  ParamDecl& enumeration(std::string name, std::vector<std::string> choices, std::string fallback,
                         std::string doc);
  ParamDecl& component(std::string name, ComponentKind kind, std::string fallback_type,
                       std::string doc);
  ParamDecl& options(std::string name, std::string doc);
  ParamDecl& section(std::string name, ParameterSpec spec, std::string doc);
  ParamDecl& required_value_lists(std::string name, std::string doc, ValueLists example);
  // A fully spelled-out declaration.
  ParamDecl& add(ParamDecl decl);
  // A rule across keys of this map (see SpecRule).
  ParameterSpec& rule(std::vector<std::string> keys,
                      std::function<std::optional<std::string>(const Parameters&)> check);
  const std::vector<SpecRule>& rules() const { return rules_; }

  const std::string& summary() const { return summary_; }
  const std::vector<ParamDecl>& entries() const { return entries_; }
  const ParamDecl* find(std::string_view name) const;
  std::vector<std::string> names() const;

  // Problems with the spec itself (duplicate or malformed names, defaults out
  // of range, enum defaults not among the choices, missing docs); empty if none.
  std::vector<std::string> problems() const;

 private:
  std::string summary_;
  std::vector<ParamDecl> entries_;
  std::vector<SpecRule> rules_;
};

// Checks one value against its declaration: the reason it is invalid, or
// nothing. Used by the YAML loader and by ParameterSpec::problems().
KITEWAKE_API std::optional<std::string> check_value(const ParamDecl& decl, const Value& v);

}  // namespace kitewake
