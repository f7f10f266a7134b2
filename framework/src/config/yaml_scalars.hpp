#pragma once
// Scalars of a YAML node as the scenario files read them (private to
// src/config): reals (with .inf), integers, booleans, and a node's shape
// for messages.

#include <yaml-cpp/yaml.h>

#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <optional>
#include <regex>
#include <set>
#include <string>

namespace kitewake::yaml_scalars {

inline std::optional<double> real(const YAML::Node& n) {
  if (!n.IsScalar()) return std::nullopt;
  std::string s = n.Scalar();
  static const std::set<std::string> pos_inf{".inf", ".Inf", ".INF", "inf", "+.inf", "infinity"};
  static const std::set<std::string> neg_inf{"-.inf", "-.Inf", "-.INF", "-inf", "-infinity"};
  if (pos_inf.count(s)) return HUGE_VAL;
  if (neg_inf.count(s)) return -HUGE_VAL;
  if (s.empty()) return std::nullopt;
  char* end = nullptr;
  errno = 0;
  const double x = std::strtod(s.c_str(), &end);
  if (end != s.c_str() + s.size() || std::isnan(x)) return std::nullopt;
  if (errno == ERANGE && std::isinf(x)) return std::nullopt;
  return x;
}

inline std::optional<std::int64_t> integer(const YAML::Node& n) {
  static const std::regex re("[-+]?[0-9]+");
  if (!n.IsScalar() || !std::regex_match(n.Scalar(), re)) return std::nullopt;
  errno = 0;
  const long long v = std::strtoll(n.Scalar().c_str(), nullptr, 10);
  if (errno == ERANGE) return std::nullopt;
  return static_cast<std::int64_t>(v);
}

inline std::optional<bool> boolean(const YAML::Node& n) {
  if (!n.IsScalar()) return std::nullopt;
  const std::string& s = n.Scalar();
  if (s == "true" || s == "True" || s == "TRUE") return true;
  if (s == "false" || s == "False" || s == "FALSE") return false;
  return std::nullopt;
}

inline std::string shape(const YAML::Node& n) {
  if (n.IsMap()) return "a map";
  if (n.IsSequence()) return "a list";
  return "'" + n.Scalar() + "'";
}

}  // namespace kitewake::yaml_scalars
