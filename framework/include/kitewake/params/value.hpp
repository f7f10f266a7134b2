#pragma once
// Parameter values as a plugin receives them: plain C++ types, never YAML.
// The host converts and validates YAML into these (config/yaml_config.hpp).

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <optional>
#include <variant>
#include <vector>

#include "kitewake/core/export.hpp"

namespace kitewake {

// Where a value came from, for error messages: file:line:column (1-based).
struct KITEWAKE_API SourceLocation {
  std::string file;
  int line = 0;
  int column = 0;
  std::string to_string() const;  // "file:line:col", or "file", or "(default)"
};

class Parameters;

// A nested component choice: `{type: NAME, ...parameters}`.
struct ComponentConfig {
  std::string type;
  std::shared_ptr<const Parameters> parameters;  // validated against the plugin's spec
  SourceLocation location;
  std::string slot;  // the key path it was given under, e.g. "wake" or "hybrid.inner"
  std::string interface_name;  // the plugin's PluginDescriptor::interface_name (a wake's face)
};

using OptionValue = std::variant<bool, std::int64_t, double, std::string>;
using OptionMap = std::vector<std::pair<std::string, OptionValue>>;  // in file order

// An option's value as a number (an integer or a real), or nothing.
inline std::optional<double> option_number(const OptionValue& v) {
  if (const auto* d = std::get_if<double>(&v)) return *d;
  if (const auto* i = std::get_if<std::int64_t>(&v)) return static_cast<double>(*i);
  return std::nullopt;
}

// Named lists of values (a sweep's `vary`): each name with its values as YAML
// scalar texts, in file order; ranges are expanded by the loader.
using ValueLists = std::vector<std::pair<std::string, std::vector<std::string>>>;

using Value = std::variant<bool, std::int64_t, double, std::string, std::vector<double>,
                           std::vector<std::string>, ComponentConfig, OptionMap, ValueLists>;

// Text of a value as it would be written in YAML (for docs and messages).
KITEWAKE_API std::string to_string(const Value& v);
KITEWAKE_API std::string to_string(const OptionValue& v);

// The validated parameters of one component: every declared name has a value
// (given or defaulted). Typed accessors throw InputError on a name that is not
// declared or a type that does not match, so a plugin bug is a message, not UB.
class KITEWAKE_API Parameters {
 public:
  void set(std::string name, Value v, SourceLocation where = {});

  bool contains(const std::string& name) const { return values_.count(name) != 0; }
  const Value& at(const std::string& name) const;
  const SourceLocation& location(const std::string& name) const;
  // True if the value was written in the config, false if it is the default.
  bool given(const std::string& name) const;

  bool get_bool(const std::string& name) const;
  std::int64_t get_int(const std::string& name) const;
  double get_real(const std::string& name) const;  // integers convert
  const std::string& get_string(const std::string& name) const;  // string or enumeration
  const std::vector<double>& get_real_vector(const std::string& name) const;
  const std::vector<std::string>& get_string_vector(const std::string& name) const;
  const ComponentConfig& get_component(const std::string& name) const;
  const OptionMap& get_options(const std::string& name) const;
  const ValueLists& get_value_lists(const std::string& name) const;

  const std::map<std::string, Value>& values() const { return values_; }

 private:
  std::map<std::string, Value> values_;
  std::map<std::string, SourceLocation> where_;
};

}  // namespace kitewake
