// Scenarios from files and dicts, their checks, and the plugins' pages.

#include "kitewake/commands/command_table.hpp"
#include "kitewake/core/error.hpp"
#include "kitewake/plugin/describe.hpp"
#include "kitewake/plugin/registry.hpp"
#include "module_support.hpp"

namespace kitewake::python {

namespace {

PyScenario load(const fs::path& file, const std::vector<fs::path>& plugin_path) {
  return {std::make_shared<Scenario>(load_scenario(file, plugin_path))};
}

}  // namespace

// A scenario from a dict (the same keys as the YAML file): written as JSON,
// which is YAML, and validated as a file standing at base_dir/<name>.
PyScenario from_dict(const py::dict& d, const fs::path& base_dir, const std::string& name,
                     const std::vector<fs::path>& plugin_path) {
  const fs::path file = (fs::absolute(base_dir.empty() ? fs::current_path() : base_dir) / name).lexically_normal();
  return {std::make_shared<Scenario>(load_scenario_from_text(scenario_text(d, file), file, plugin_path))};
}

namespace {

py::list plugins(const std::vector<fs::path>& plugin_path) {
  PluginRegistry reg;
  reg.discover(plugin_search_path(plugin_path));
  py::list out;
  for (const auto& r : reg.records()) {
    py::dict d;
    d["name"] = r.descriptor.name;
    d["kind"] = std::string(to_string(r.descriptor.kind));
    d["version"] = r.descriptor.version;
    d["summary"] = r.descriptor.summary;
    d["interface"] = r.descriptor.interface_name;
    d["file"] = r.file;
    out.append(d);
  }
  return out;
}

std::string describe(const std::string& name, const std::vector<fs::path>& plugin_path) {
  PluginRegistry reg;
  reg.discover(plugin_search_path(plugin_path));
  const PluginRecord* r = reg.find(name);
  if (!r) throw InputError("describe: no plugin named '" + name + "'");
  return describe_markdown(r->descriptor);
}

}  // namespace

void register_scenarios(py::module_& m) {
  py::class_<PyScenario>(m, "Scenario", "A validated scenario (kitewake.load or kitewake.from_dict).")
      .def_property_readonly("file", [](const PyScenario& s) { return s.scenario->file; })
      .def("__repr__", &PyScenario::repr);

  const std::vector<fs::path> none;
  m.def("load", &load, py::arg("file"), py::arg("plugin_path") = none,
        "Load and validate a scenario YAML file (InputError with the location of every problem).");
  m.def("from_dict", &from_dict, py::arg("scenario"), py::arg("base_dir") = fs::path(),
        py::arg("name") = std::string("<dict>.yaml"), py::arg("plugin_path") = none,
        "A scenario from a dict with the keys of a scenario file, validated as a file named `name` in `base_dir` "
        "(relative paths resolve there; default: the working directory).");
  m.def(
      "check", [](const PyScenario& s) { return check_scenario(*s.scenario); }, py::arg("scenario"),
      "What `kitewake check` checks: the components constructed and each command's checks; their lines.");
  m.def("plugins", &plugins, py::arg("plugin_path") = none, "Every plugin found: name, kind, version, summary.");
  m.def("describe", &describe, py::arg("name"), py::arg("plugin_path") = none,
        "A plugin's page (Markdown), as `kitewake describe NAME`.");
}

}  // namespace kitewake::python
