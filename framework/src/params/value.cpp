#include "kitewake/params/value.hpp"

#include <fmt/format.h>

#include <cmath>

#include "kitewake/core/error.hpp"

namespace kitewake {

std::string SourceLocation::to_string() const {
  if (file.empty()) return "(default)";
  if (line <= 0) return file;
  return fmt::format("{}:{}:{}", file, line, column);
}

namespace {
std::string real_text(double x) {
  if (std::isinf(x)) return x > 0 ? ".inf" : "-.inf";
  return fmt::format("{}", x);
}
std::string quoted(const std::string& s) { return "\"" + s + "\""; }
}  // namespace

std::string to_string(const OptionValue& v) {
  return std::visit(
      [](const auto& x) -> std::string {
        using T = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<T, bool>) return x ? "true" : "false";
        else if constexpr (std::is_same_v<T, std::int64_t>) return fmt::format("{}", x);
        else if constexpr (std::is_same_v<T, double>) return real_text(x);
        else return quoted(x);
      },
      v);
}

std::string to_string(const Value& v) {
  return std::visit(
      [](const auto& x) -> std::string {
        using T = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<T, bool>) return x ? "true" : "false";
        else if constexpr (std::is_same_v<T, std::int64_t>) return fmt::format("{}", x);
        else if constexpr (std::is_same_v<T, double>) return real_text(x);
        else if constexpr (std::is_same_v<T, std::string>) return quoted(x);
        else if constexpr (std::is_same_v<T, std::vector<double>>) {
          std::string s = "[";
          for (std::size_t i = 0; i < x.size(); ++i) s += (i ? ", " : "") + real_text(x[i]);
          return s + "]";
        } else if constexpr (std::is_same_v<T, std::vector<std::string>>) {
          std::string s = "[";
          for (std::size_t i = 0; i < x.size(); ++i) s += (i ? ", " : "") + quoted(x[i]);
          return s + "]";
        } else if constexpr (std::is_same_v<T, ComponentConfig>) {
          return x.type.empty() ? std::string("(none)") : "{type: " + x.type + "}";
        } else if constexpr (std::is_same_v<T, ValueLists>) {
          std::string s = "{";
          for (std::size_t i = 0; i < x.size(); ++i) s += (i ? ", " : "") + x[i].first + ": " + to_string(Value(x[i].second));
          return s + "}";
        } else {
          std::string s = "{";
          for (std::size_t i = 0; i < x.size(); ++i)
            s += (i ? ", " : "") + x[i].first + ": " + to_string(x[i].second);
          return s + "}";
        }
      },
      v);
}

void Parameters::set(std::string name, Value v, SourceLocation where) {
  where_[name] = std::move(where);
  values_[std::move(name)] = std::move(v);
}

const Value& Parameters::at(const std::string& name) const {
  auto it = values_.find(name);
  if (it == values_.end())
    throw InputError("parameter '" + name + "' is not declared in this component's spec");
  return it->second;
}

const SourceLocation& Parameters::location(const std::string& name) const {
  static const SourceLocation none;
  auto it = where_.find(name);
  return it == where_.end() ? none : it->second;
}

bool Parameters::given(const std::string& name) const { return !location(name).file.empty(); }

namespace {
template <class T>
const T& typed(const Parameters& p, const std::string& name, const char* what) {
  const Value& v = p.at(name);
  if (const T* x = std::get_if<T>(&v)) return *x;
  throw InputError("parameter '" + name + "' is not " + what + " (plugin reads it with the wrong type)");
}
}  // namespace

bool Parameters::get_bool(const std::string& n) const { return typed<bool>(*this, n, "a bool"); }
std::int64_t Parameters::get_int(const std::string& n) const {
  return typed<std::int64_t>(*this, n, "an integer");
}
double Parameters::get_real(const std::string& n) const {
  const Value& v = at(n);
  if (const auto* i = std::get_if<std::int64_t>(&v)) return static_cast<double>(*i);
  return typed<double>(*this, n, "a real");
}
const std::string& Parameters::get_string(const std::string& n) const {
  return typed<std::string>(*this, n, "a string");
}
const std::vector<double>& Parameters::get_real_vector(const std::string& n) const {
  return typed<std::vector<double>>(*this, n, "a real vector");
}
const std::vector<std::string>& Parameters::get_string_vector(const std::string& n) const {
  return typed<std::vector<std::string>>(*this, n, "a string list");
}
const ComponentConfig& Parameters::get_component(const std::string& n) const {
  return typed<ComponentConfig>(*this, n, "a component");
}
const OptionMap& Parameters::get_options(const std::string& n) const {
  return typed<OptionMap>(*this, n, "an options map");
}

const ValueLists& Parameters::get_value_lists(const std::string& n) const {
  return typed<ValueLists>(*this, n, "named lists of values");
}

}  // namespace kitewake
