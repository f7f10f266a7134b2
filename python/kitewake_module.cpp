// `import kitewake`: scenarios, checks, plugin pages and `optimize` from
// Python, with the framework's own validation and errors. Results come back
// as dicts and NumPy arrays; the solver runs with the GIL released.
//
//   import kitewake
//   sc = kitewake.load("models/dual_kite_paper_ni.yaml")
//   r = kitewake.optimize(sc, out="results/ni")
//   r["summary"]["avg_tether_force_N"], r["trajectory"]["x"]   # (nodes, states)
//
// Errors: kitewake.InputError (a ValueError) with .file, .line, .column and
// .key of the first problem; kitewake.RunError (a RuntimeError).

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>
#include <unistd.h>

#include <filesystem>
#include <regex>
#include <string>
#include <vector>

#include "kitewake/commands/command_table.hpp"
#include "kitewake/commands/optimize.hpp"
#include "kitewake/core/atomic_file.hpp"
#include "kitewake/core/error.hpp"
#include "kitewake/plugin/describe.hpp"
#include "kitewake/plugin/registry.hpp"

namespace py = pybind11;
namespace fs = std::filesystem;
using namespace kitewake;

namespace {

py::object input_error_type, run_error_type;

// "file:line:column: key: reason" (the loader's form) into the exception's
// attributes; the parts a message lacks are None.
void raise_input_error(const InputError& e) {
  const std::string what = e.what();
  const std::string first = what.substr(0, what.find('\n'));
  py::object err = input_error_type(what);
  err.attr("file") = py::none();
  err.attr("line") = py::none();
  err.attr("column") = py::none();
  err.attr("key") = py::none();
  static const std::regex located(R"(^(.*?):(\d+):(\d+): (?:([A-Za-z_][\w.\[\]]*): )?)");
  static const std::regex file_only(R"(^([^:\s][^:]*\.ya?ml): )");
  std::smatch m;
  if (std::regex_search(first, m, located)) {
    err.attr("file") = m[1].str();
    err.attr("line") = std::stoi(m[2].str());
    err.attr("column") = std::stoi(m[3].str());
    if (m[4].matched) err.attr("key") = m[4].str();
  } else if (std::regex_search(first, m, file_only)) {
    err.attr("file") = m[1].str();
  }
  PyErr_SetObject(input_error_type.ptr(), err.ptr());
}

// A loaded scenario; Python holds it, the runs read it.
struct PyScenario {
  std::shared_ptr<Scenario> scenario;
  std::string repr() const { return "<kitewake.Scenario " + scenario->file.string() + ">"; }
};

// Rows of equal length into a (rows, columns) float64 array.
py::array_t<double> matrix(const std::vector<std::vector<double>>& rows) {
  const std::size_t n = rows.size(), m = rows.empty() ? 0 : rows.front().size();
  py::array_t<double> a({n, m});
  auto v = a.mutable_unchecked<2>();
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < m; ++j) v(i, j) = rows[i][j];
  return a;
}

py::array_t<double> vector(const std::vector<double>& v) { return py::array_t<double>(v.size(), v.data()); }

py::dict result_dict(const OptimizeResult& r, const fs::path& out) {
  py::dict d;
  d["status"] = r.status;
  d["summary"] = py::module_::import("json").attr("loads")(r.summary_json);
  d["out"] = out;
  const OcpTrajectory& t = r.trajectory;
  py::dict traj;
  traj["period"] = t.period;
  traj["time"] = vector(t.time);
  traj["x"] = matrix(t.x);
  traj["u"] = matrix(t.u);
  traj["z"] = matrix(t.z);
  traj["w"] = matrix(t.w);
  traj["outputs"] = matrix(t.outputs);
  traj["theta"] = vector(t.theta);
  traj["x0"] = vector(t.x0);
  traj["interval_controls"] = matrix(t.interval_controls);
  d["trajectory"] = traj;
  py::dict names;
  names["states"] = r.state_names;
  names["controls"] = r.control_names;
  names["algebraics"] = r.algebraic_names;
  names["parameters"] = r.parameter_names;
  names["outputs"] = r.output_names;
  d["names"] = names;
  py::dict sol;
  sol["names"] = r.variable_names;
  sol["values"] = vector(r.solution);
  d["solution"] = sol;
  return d;
}

PyScenario load(const fs::path& file, const std::vector<fs::path>& plugin_path) {
  return {std::make_shared<Scenario>(load_scenario(file, plugin_path))};
}

// A scenario from a dict (the same keys as the YAML file): written as JSON,
// which is YAML, and validated as a file standing at base_dir/<name>.
PyScenario from_dict(const py::dict& d, const fs::path& base_dir, const std::string& name,
                     const std::vector<fs::path>& plugin_path) {
  const std::string text = py::module_::import("json").attr("dumps")(d, py::arg("indent") = 1).cast<std::string>();
  const fs::path file = (fs::absolute(base_dir.empty() ? fs::current_path() : base_dir) / name).lexically_normal();
  return {std::make_shared<Scenario>(load_scenario_from_text(text, file, plugin_path))};
}

py::dict optimize(const PyScenario& s, const fs::path& out_dir) {
  fs::path out = out_dir;
  if (out.empty()) out = fs::temp_directory_path() / ("kitewake-python-" + std::to_string(::getpid())) / "optimize";
  OptimizeResult r;
  std::string error;
  {
    py::gil_scoped_release release;
    try {
      prepare_output_directory(out);
      run_optimize(*s.scenario, out, Stage::run, &r);
    } catch (const RunError& e) {
      if (r.status.empty()) throw;  // nothing was computed to return
      error = e.what();              // a failed solve: its last iterate is the result
    }
  }
  py::dict d = result_dict(r, out);
  d["error"] = error.empty() ? py::object(py::none()) : py::object(py::str(error));
  return d;
}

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

PYBIND11_MODULE(kitewake, m) {
  m.doc() = "kitewake: wake-aware simulation and optimal control of crosswind kites";
  input_error_type = py::reinterpret_steal<py::object>(
      PyErr_NewExceptionWithDoc("kitewake.InputError",
                                "Bad input (a scenario, data file or plugin): .file, .line, .column and .key "
                                "locate the first problem (None where the message has none).",
                                PyExc_ValueError, nullptr));
  run_error_type = py::reinterpret_steal<py::object>(PyErr_NewExceptionWithDoc(
      "kitewake.RunError", "A computation that was set up correctly and failed.", PyExc_RuntimeError, nullptr));
  m.attr("InputError") = input_error_type;
  m.attr("RunError") = run_error_type;
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      raise_input_error(e);
    } catch (const RunError& e) {
      PyErr_SetString(run_error_type.ptr(), e.what());
    }
  });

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
  m.def("optimize", &optimize, py::arg("scenario"), py::arg("out") = fs::path(),
        "Run the scenario's `optimize:` section. Returns a dict: status, summary (summary.json), trajectory "
        "(NumPy arrays: time, x, u, z, w, outputs by node), names, solution (every NLP variable: a warm start), "
        "out (the directory with the CLI's files; default a temporary one) and error (the reason of a failed "
        "solve, else None).");
}
