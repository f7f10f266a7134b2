#pragma once
// Strict validation of a YAML map against a ParameterSpec (private to
// src/config): every error of the file with its file:line:col, the given
// keys converted (yaml_convert.cpp), the defaults filled, the modes' and the
// rules' checks across keys. load_yaml_text (yaml_config.cpp) runs it.

#include <yaml-cpp/yaml.h>

#include <optional>
#include <set>
#include <string>
#include <vector>

#include "kitewake/params/parameter_spec.hpp"
#include "kitewake/params/value.hpp"
#include "kitewake/plugin/registry.hpp"

namespace kitewake {

class Validator {
 public:
  Validator(std::string file, const PluginRegistry& registry) : file_(std::move(file)), registry_(registry) {}

  SourceLocation where(const YAML::Node& n) const;
  void error(const SourceLocation& at, const std::string& path, const std::string& msg);
  const std::vector<std::string>& errors() const { return errors_; }

  // Validates the map `node` against `spec` into `out`. `skip_type` lets the
  // `type:` key of a component through.
  void map(const YAML::Node& node, const ParameterSpec& spec, const std::string& path, Parameters& out,
           bool skip_type);

 private:
  // map's steps, in order: the keys given, the defaults of the others, the
  // keys a mode requires, the keys of other modes, the rules across keys.
  std::set<std::string> read_given(const YAML::Node& node, const ParameterSpec& spec, const std::string& path,
                                   Parameters& out, bool skip_type);
  void fill_defaults(const YAML::Node& node, const ParameterSpec& spec, const std::string& path,
                     const std::set<std::string>& seen, Parameters& out);
  void check_modes(const YAML::Node& node, const ParameterSpec& spec, const std::string& path, const Parameters& out);
  void check_rules(const YAML::Node& node, const ParameterSpec& spec, const std::string& path, const Parameters& out);

  // A file-valued string (ParamDecl::file_path), relative to this file's directory.
  Value absolute_path(Value v) const;
  const ParameterSpec* spec_of(const std::string& type, const ParamDecl& d, const YAML::Node& at,
                               const std::string& path);
  // yaml_convert.cpp: a value of the declared type, or an error.
  std::optional<Value> convert(const ParamDecl& d, const YAML::Node& n, const std::string& path);
  std::optional<Value> real_list(const YAML::Node& n, const std::string& path);
  std::optional<Value> string_list(const YAML::Node& n, const std::string& path);
  std::optional<Value> options(const YAML::Node& n, const std::string& path);
  std::optional<Value> value_lists(const YAML::Node& n, const std::string& path);
  std::optional<std::vector<std::string>> value_list(const YAML::Node& n, const std::string& path);
  std::optional<std::vector<std::string>> value_range(const YAML::Node& n, const std::string& path);
  std::optional<Value> component(const ParamDecl& d, const YAML::Node& n, const std::string& path);

  std::string file_;
  const PluginRegistry& registry_;
  std::vector<std::string> errors_;
};

}  // namespace kitewake
