#pragma once
// What the parts of `import kitewake` share: the scenario Python holds, the
// conversions to NumPy arrays and dicts, and each part's registration.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "kitewake/config/scenario.hpp"
#include "kitewake/io/csv.hpp"
#include "kitewake/plugin/registry.hpp"

namespace kitewake::python {

namespace py = pybind11;
namespace fs = std::filesystem;

// A loaded scenario; Python holds it, the runs read it.
struct PyScenario {
  std::shared_ptr<Scenario> scenario;
  std::string repr() const { return "<kitewake.Scenario " + scenario->file.string() + ">"; }
};

// A scenario from a dict with a scenario file's keys, validated as a file
// standing at base_dir/name (scenarios.cpp; also makes single components).
PyScenario from_dict(const py::dict& d, const fs::path& base_dir, const std::string& name,
                     const std::vector<fs::path>& plugin_path);

// A scenario dict as the text of the file `file` it stands for (JSON); a
// value JSON cannot hold is an InputError naming `file` and the key path
// (dict_as_json.cpp).
std::string scenario_text(const py::dict& d, const fs::path& file);

// One component alone, made from its settings as a scenario's `key:`
// section would be (the same validation and errors); the scenario keeps
// the plugin library loaded while Python holds the component.
template <class T>
struct PyComponent {
  std::shared_ptr<Scenario> scenario;
  std::shared_ptr<const T> model;
};

template <class T>
PyComponent<T> component_from_dict(const py::dict& settings, const std::string& key, ComponentKind kind,
                                   const char* what, const std::vector<fs::path>& plugin_path) {
  py::dict root;
  root[py::str(key)] = settings;
  const PyScenario s = from_dict(root, fs::path(), "<" + key + ">.yaml", plugin_path);
  return {s.scenario, s.scenario->registry->create_as<T>(s.scenario->root.get_component(key), kind, what)};
}

// Rows of equal length into a (rows, columns) float64 array.
py::array_t<double> matrix(const std::vector<std::vector<double>>& rows);
py::array_t<double> vector(const std::vector<double>& v);
// [a][b][c] into an (a, b, c) float64 array.
py::array_t<double> cube(const std::vector<std::vector<std::vector<double>>>& v);
// A table's columns as arrays, by name.
py::dict columns_of(const NumberTable& t);
py::object json_loads(const std::string& text);

// Each part's functions and classes, added to the module.
void register_errors(py::module_& m);
void register_scenarios(py::module_& m);
void register_commands(py::module_& m);
void register_element_wake(py::module_& m);
void register_dynamics(py::module_& m);

}  // namespace kitewake::python
