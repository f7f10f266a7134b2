#include "yaml_validator.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>

#include "kitewake/core/text.hpp"

namespace kitewake {

SourceLocation Validator::where(const YAML::Node& n) const {
  const YAML::Mark m = n.Mark();
  if (m.line < 0) return {file_, 0, 0};
  return {file_, m.line + 1, m.column + 1};
}

void Validator::error(const SourceLocation& at, const std::string& path, const std::string& msg) {
  // One line per problem, whatever the quoted values hold.
  errors_.push_back(one_line(fmt::format("{}: {}{}", at.to_string(), path.empty() ? "" : path + ": ", msg)));
}

Value Validator::absolute_path(Value v) const {
  auto resolve = [&](std::string& s) {
    if (s.empty() || std::filesystem::path(s).is_absolute()) return;
    s = (std::filesystem::absolute(std::filesystem::path(file_)).parent_path() / s).lexically_normal().string();
  };
  if (auto* s = std::get_if<std::string>(&v)) resolve(*s);
  if (auto* list = std::get_if<std::vector<std::string>>(&v))
    for (auto& s : *list) resolve(s);
  return v;
}

void Validator::map(const YAML::Node& node, const ParameterSpec& spec, const std::string& path, Parameters& out,
                    bool skip_type) {
  const std::set<std::string> seen = read_given(node, spec, path, out, skip_type);
  fill_defaults(node, spec, path, seen, out);
  check_modes(node, spec, path, out);
  check_rules(node, spec, path, out);
}

// Each key given: a name of the spec, once, with a value of its type within
// its range (file paths made absolute).
std::set<std::string> Validator::read_given(const YAML::Node& node, const ParameterSpec& spec,
                                            const std::string& path, Parameters& out, bool skip_type) {
  std::set<std::string> seen;
  if (!node || node.IsNull()) return seen;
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
        hint = spec.entries().empty() ? "; this component takes no parameters" : "; valid keys: " + join(spec.names());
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
  return seen;
}

// The keys not given: required ones are errors, the others take their
// defaults. A component slot with a default plugin gets that plugin's
// defaults; an absent section stays absent (parameters == nullptr), so a
// section with required keys is only required when it is used.
void Validator::fill_defaults(const YAML::Node& node, const ParameterSpec& spec, const std::string& path,
                              const std::set<std::string>& seen, Parameters& out) {
  for (const auto& d : spec.entries()) {
    if (seen.count(d.name)) continue;
    const std::string kpath = path.empty() ? d.name : path + "." + d.name;
    if (d.required()) {
      error(where(node), path, fmt::format("missing required key '{}' ({}{}: {})", d.name, to_string(d.type),
                                           d.unit.empty() ? "" : ", " + d.unit, d.doc));
      continue;
    }
    Value v = *d.default_value;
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
}

// The keys a mode requires (ParamDecl::required_when), then the keys given
// for another mode (ParamDecl::only_when).
void Validator::check_modes(const YAML::Node& node, const ParameterSpec& spec, const std::string& path,
                            const Parameters& out) {
  for (const auto& d : spec.entries()) {
    if (d.when_key.empty() || out.given(d.name) || !out.contains(d.when_key)) continue;
    const std::string& mode = out.get_string(d.when_key);
    if (std::find(d.when_values.begin(), d.when_values.end(), mode) == d.when_values.end()) continue;
    error(where(node), path,
          fmt::format("missing required key '{}' (required when {} is {}; {}{}: {})", d.name, d.when_key, mode,
                      to_string(d.type), d.unit.empty() ? "" : ", " + d.unit, d.doc));
  }
  for (const auto& d : spec.entries()) {
    if (d.only_key.empty() || !out.given(d.name) || !out.contains(d.only_key)) continue;
    const std::string& mode = out.get_string(d.only_key);
    if (std::find(d.only_values.begin(), d.only_values.end(), mode) != d.only_values.end()) continue;
    error(out.location(d.name), path.empty() ? d.name : path + "." + d.name,
          fmt::format("applies only when {} is {}, not {}", d.only_key, join(d.only_values, " or "), mode));
  }
}

// Rules across keys, each once its keys have values (a key with an error has
// none), so they are reported with the other errors of the file, at the
// first of its keys that was given.
void Validator::check_rules(const YAML::Node& node, const ParameterSpec& spec, const std::string& path,
                            const Parameters& out) {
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

// The spec of the plugin a component slot names: it must exist and be of the
// slot's kind.
const ParameterSpec* Validator::spec_of(const std::string& type, const ParamDecl& d, const YAML::Node& at,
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

}  // namespace kitewake
