#include "kitewake/config/yaml_config.hpp"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include "kitewake/core/error.hpp"
#include "kitewake/core/text.hpp"
#include "kitewake/plugin/registry.hpp"
#include "kitewake/io/input_file.hpp"

namespace kitewake {

namespace {

class Validator {
 public:
  Validator(std::string file, const PluginRegistry& registry)
      : file_(std::move(file)), registry_(registry) {}

  SourceLocation where(const YAML::Node& n) const {
    const YAML::Mark m = n.Mark();
    if (m.line < 0) return {file_, 0, 0};
    return {file_, m.line + 1, m.column + 1};
  }

  void error(const SourceLocation& at, const std::string& path, const std::string& msg) {
    errors_.push_back(fmt::format("{}: {}{}", at.to_string(), path.empty() ? "" : path + ": ", msg));
  }

  const std::vector<std::string>& errors() const { return errors_; }

  // A file-valued string (ParamDecl::file_path), relative to this file's directory.
  Value absolute_path(Value v) const {
    auto resolve = [&](std::string& s) {
      if (s.empty() || std::filesystem::path(s).is_absolute()) return;
      s = (std::filesystem::absolute(std::filesystem::path(file_)).parent_path() / s).lexically_normal().string();
    };
    if (auto* s = std::get_if<std::string>(&v)) resolve(*s);
    if (auto* list = std::get_if<std::vector<std::string>>(&v))
      for (auto& s : *list) resolve(s);
    return v;
  }

  // Validates the map `node` against `spec` into `out`. `skip_type` lets the
  // `type:` key of a component through.
  void map(const YAML::Node& node, const ParameterSpec& spec, const std::string& path,
           Parameters& out, bool skip_type) {
    std::set<std::string> seen;
    if (node && !node.IsNull()) {
      for (auto it = node.begin(); it != node.end(); ++it) {
        const YAML::Node key = it->first;  // copies: the iterator yields a temporary
        const YAML::Node val = it->second;
        if (!key.IsScalar()) {
          error(where(key), path, "keys must be plain names");
          continue;
        }
        const std::string k = key.Scalar();
        const std::string kpath = path.empty() ? k : path + "." + k;
        if (!seen.insert(k).second) {
          error(where(key), path, "duplicate key '" + k + "'");
          continue;
        }
        if (skip_type && k == "type") continue;
        const ParamDecl* d = spec.find(k);
        if (!d) {
          std::string hint = did_you_mean(k, spec.names());
          if (hint.empty())
            hint = spec.entries().empty() ? "; this component takes no parameters"
                                          : "; valid keys: " + join(spec.names());
          error(where(key), path, "unknown key '" + k + "'" + hint);
          continue;
        }
        if (val.IsNull()) {
          error(where(key), kpath, "no value given");
          continue;
        }
        if (auto v = convert(*d, val, kpath)) {
          if (auto why = check_value(*d, *v)) error(where(val), kpath, *why);
          else out.set(k, d->file_path ? absolute_path(std::move(*v)) : std::move(*v), where(val));
        }
      }
    }
    for (const auto& d : spec.entries()) {
      if (seen.count(d.name)) continue;
      const std::string kpath = path.empty() ? d.name : path + "." + d.name;
      if (d.required()) {
        error(where(node), path, fmt::format("missing required key '{}' ({}{}: {})", d.name,
                                             to_string(d.type), d.unit.empty() ? "" : ", " + d.unit,
                                             d.doc));
        continue;
      }
      Value v = *d.default_value;
      // A component slot with a default plugin gets that plugin's defaults;
      // an absent section stays absent (parameters == nullptr), so a section
      // with required keys is only required when it is used.
      if (d.type == ParamType::component || d.type == ParamType::section) {
        auto& c = std::get<ComponentConfig>(v);
        c.slot = kpath;
        c.location = {};
        if (d.type == ParamType::component && !c.type.empty()) {
          auto params = std::make_shared<Parameters>();
          const YAML::Node empty;
          if (const ParameterSpec* sub = spec_of(c.type, d, node, kpath)) map(empty, *sub, kpath, *params, false);
          c.parameters = params;
        }
      }
      out.set(d.name, std::move(v));
    }
    // Keys a mode requires (ParamDecl::required_when).
    for (const auto& d : spec.entries()) {
      if (d.when_key.empty() || out.given(d.name) || !out.contains(d.when_key)) continue;
      const std::string& mode = out.get_string(d.when_key);
      if (std::find(d.when_values.begin(), d.when_values.end(), mode) == d.when_values.end()) continue;
      error(where(node), path,
            fmt::format("missing required key '{}' (required when {} is {}; {}{}: {})", d.name, d.when_key, mode,
                        to_string(d.type), d.unit.empty() ? "" : ", " + d.unit, d.doc));
    }
    // Keys of other modes (ParamDecl::only_when).
    for (const auto& d : spec.entries()) {
      if (d.only_key.empty() || !out.given(d.name) || !out.contains(d.only_key)) continue;
      const std::string& mode = out.get_string(d.only_key);
      if (std::find(d.only_values.begin(), d.only_values.end(), mode) != d.only_values.end()) continue;
      error(out.location(d.name), path.empty() ? d.name : path + "." + d.name,
            fmt::format("applies only when {} is {}, not {}", d.only_key, join(d.only_values, " or "), mode));
    }
    // Rules across keys, each once its keys have values (a key with an error
    // has none), so they are reported with the other errors of the file.
    for (const auto& r : spec.rules()) {
      if (!std::all_of(r.keys.begin(), r.keys.end(), [&](const std::string& k) { return out.contains(k); })) continue;
      std::optional<std::string> why;
      try {
        why = r.check(out);
      } catch (const std::exception&) {
        continue;  // it reads a value that did not validate: that error is reported already
      }
      if (!why) continue;
      std::string key = r.keys.front();
      for (const auto& k : r.keys)
        if (out.given(k)) {
          key = k;
          break;
        }
      const SourceLocation at = out.given(key) ? out.location(key) : where(node);
      error(at, path.empty() ? key : path + "." + key, *why);
    }
  }

 private:
  const ParameterSpec* spec_of(const std::string& type, const ParamDecl& d, const YAML::Node& at,
                               const std::string& path) {
    const PluginRecord* r = registry_.find(type);
    if (!r) {
      std::string hint;
      if (auto s = registry_.suggest(type, d.kind); !s.empty()) hint = "; did you mean '" + s + "'?";
      else {
        std::vector<std::string> names;
        for (const auto* p : registry_.of_kind(*d.kind)) names.push_back(p->descriptor.name);
        hint = names.empty() ? "; no " + std::string(to_string(*d.kind)) + " plugins were found"
                             : "; available: " + join(names);
      }
      error(where(at), path,
            fmt::format("no {} plugin named '{}'{}{}", to_string(*d.kind), type, hint, registry_.failures_text()));
      return nullptr;
    }
    if (r->descriptor.kind != *d.kind) {
      error(where(at), path,
            fmt::format("'{}' is a {} plugin ({}), but this slot needs a {} plugin", type,
                        to_string(r->descriptor.kind), r->file.string(), to_string(*d.kind)));
      return nullptr;
    }
    return &r->descriptor.spec;
  }

  std::optional<double> real(const YAML::Node& n) {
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

  std::optional<std::int64_t> integer(const YAML::Node& n) {
    static const std::regex re("[-+]?[0-9]+");
    if (!n.IsScalar() || !std::regex_match(n.Scalar(), re)) return std::nullopt;
    errno = 0;
    const long long v = std::strtoll(n.Scalar().c_str(), nullptr, 10);
    if (errno == ERANGE) return std::nullopt;
    return static_cast<std::int64_t>(v);
  }

  std::optional<bool> boolean(const YAML::Node& n) {
    if (!n.IsScalar()) return std::nullopt;
    const std::string& s = n.Scalar();
    if (s == "true" || s == "True" || s == "TRUE") return true;
    if (s == "false" || s == "False" || s == "FALSE") return false;
    return std::nullopt;
  }

  std::string shape(const YAML::Node& n) {
    if (n.IsMap()) return "a map";
    if (n.IsSequence()) return "a list";
    return "'" + n.Scalar() + "'";
  }

  // One list of a value_lists map: scalars as written, or a range
  // {from, to, count} (evenly spaced, both ends in) or {from, to, step}.
  std::optional<std::vector<std::string>> value_list(const YAML::Node& n, const std::string& path) {
    std::vector<std::string> v;
    if (n.IsSequence()) {
      for (std::size_t i = 0; i < n.size(); ++i) {
        if (n[i].IsNull()) {  // `~`: kept as its text (a sweep removes the key)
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
      const double from_value = *from_given, to_value = *to_given;
      const double* from = &from_value;
      const double* to = &to_value;
      auto text = [](double x) { return fmt::format("{:.10g}", x); };
      if (n["count"]) {
        const auto c = integer(n["count"]);
        if (!c || *c < 1) {
          error(where(n["count"]), path + ".count", "must be an integer of at least 1");
          return std::nullopt;
        }
        for (std::int64_t i = 0; i < *c; ++i)
          v.push_back(text(*c == 1 ? *from : *from + (*to - *from) * static_cast<double>(i) / static_cast<double>(*c - 1)));
      } else {
        const auto s = real(n["step"]);
        if (!s || !(*s > 0) || *to < *from) {
          error(where(n["step"]), path + ".step", "must be a number > 0, with to >= from");
          return std::nullopt;
        }
        for (int i = 0; *from + i * *s <= *to + 1e-9 * std::abs(*s); ++i) v.push_back(text(*from + i * *s));
      }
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

  std::optional<Value> convert(const ParamDecl& d, const YAML::Node& n, const std::string& path) {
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
      case ParamType::real_vector: {
        if (!n.IsSequence()) return bad("a list of real numbers like [1, 2, 3]");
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
      case ParamType::string_vector: {
        if (!n.IsSequence()) return bad("a list of strings");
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
      case ParamType::options: {
        if (!n.IsMap()) return bad("a map of options");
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
      case ParamType::value_lists: {
        if (!n.IsMap()) return bad("a map of names to lists of values");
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
      case ParamType::section: {
        if (!n.IsMap()) return bad("a map");
        auto params = std::make_shared<Parameters>();
        map(n, *d.section_spec, path, *params, false);
        return Value{ComponentConfig{"", params, where(n), path, ""}};
      }
      case ParamType::component: {
        std::string type;
        YAML::Node body;
        if (n.IsScalar()) {
          type = n.Scalar();  // shorthand: `wake: vortex_dipole`
        } else if (n.IsMap()) {
          const YAML::Node t = n["type"];
          if (!t || !t.IsScalar() || t.Scalar().empty()) {
            error(where(n), path, fmt::format("missing 'type:' choosing the {} plugin", to_string(*d.kind)));
            return std::nullopt;
          }
          type = t.Scalar();
          body = n;
        } else {
          return bad("a plugin name or a map with 'type:'");
        }
        const ParameterSpec* sub = spec_of(type, d, n.IsMap() ? n["type"] : n, path);
        if (!sub) return std::nullopt;
        auto params = std::make_shared<Parameters>();
        map(body, *sub, path, *params, true);
        return Value{ComponentConfig{type, params, where(n), path, registry_.find(type)->descriptor.interface_name}};
      }
    }
    return std::nullopt;
  }

  std::string file_;
  const PluginRegistry& registry_;
  std::vector<std::string> errors_;
};

}  // namespace

Parameters load_yaml_text(const std::string& text, const std::string& file, const ParameterSpec& spec,
                          const PluginRegistry& registry) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(fmt::format("{}:{}:{}: YAML syntax error: {}", file, e.mark.line + 1,
                                 e.mark.column + 1, e.msg));
  }
  Validator v(file, registry);
  Parameters out;
  if (root && !root.IsNull() && !root.IsMap()) {
    v.error(v.where(root), "", "the file must be a map of keys, got " +
                                   std::string(root.IsSequence() ? "a list" : "a single value"));
  } else {
    v.map(root, spec, "", out, false);
  }
  if (!v.errors().empty()) throw InputError(join(v.errors(), "\n"));
  return out;
}

Parameters load_yaml_file(const std::filesystem::path& file, const ParameterSpec& spec,
                          const PluginRegistry& registry) {
  return load_yaml_text(read_input_file(file), file.string(), spec, registry);
}

Parameters example_parameters_with(const ParameterSpec& spec, const PluginRegistry& registry,
                                   const std::vector<std::pair<std::string, std::string>>& overrides,
                                   const std::string& label) {
  std::string yaml = "{";
  bool first = true;
  auto add = [&](const std::string& key, const std::string& text) {
    yaml += (first ? "" : ", ") + key + ": " + text;
    first = false;
  };
  for (const auto& d : spec.entries()) {
    const bool overridden = std::any_of(overrides.begin(), overrides.end(), [&](auto& o) { return o.first == d.name; });
    if (d.required() && d.example && !overridden) add(d.name, to_string(*d.example));
  }
  for (const auto& [key, text] : overrides) add(key, text);
  yaml += "}";
  return load_yaml_text(yaml, label, spec, registry);
}

}  // namespace kitewake
