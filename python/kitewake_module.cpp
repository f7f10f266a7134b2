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
#include <memory>
#include <regex>
#include <string>
#include <vector>

#include "kitewake/commands/command_table.hpp"
#include "kitewake/commands/optimize.hpp"
#include "kitewake/commands/probe.hpp"
#include "kitewake/commands/steady.hpp"
#include "kitewake/interfaces/wake_model.hpp"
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

// progress(step, iteration, objective, infeasibility) at every solver
// iteration; it returns False to stop. Ctrl-C (or a KeyboardInterrupt from
// the callback) stops the solve cleanly: the last iterate comes back with
// "interrupted": True.
py::dict optimize(const PyScenario& s, const fs::path& out_dir, const py::object& progress) {
  fs::path out = out_dir;
  if (out.empty()) out = fs::temp_directory_path() / ("kitewake-python-" + std::to_string(::getpid())) / "optimize";
  OptimizeResult r;
  std::string error;
  bool interrupted = false;
  std::unique_ptr<py::error_already_set> callback_error;  // destroyed with the GIL held (below)
  OptimizeHooks hooks;
  hooks.result = &r;
  hooks.on_iteration = [&](const std::string& step, const IterationInfo& info) {
    py::gil_scoped_acquire gil;
    if (PyErr_CheckSignals() != 0) {  // Ctrl-C while the solver ran
      PyErr_Clear();
      interrupted = true;
      return false;
    }
    if (progress.is_none()) return true;
    try {
      const py::object keep = progress(step, info.iteration, info.objective, info.primal_infeasibility);
      return keep.is_none() || keep.cast<bool>();
    } catch (py::error_already_set& e) {
      if (e.matches(PyExc_KeyboardInterrupt)) interrupted = true;
      else callback_error = std::make_unique<py::error_already_set>(std::move(e));
      return false;
    }
  };
  {
    py::gil_scoped_release release;
    try {
      prepare_output_directory(out);
      run_optimize(*s.scenario, out, Stage::run, hooks);
    } catch (const RunError& e) {
      if (r.status.empty()) throw;  // nothing was computed to return
      error = e.what();              // a failed or stopped solve: its last iterate is the result
    }
  }
  if (callback_error) throw *callback_error;
  py::dict d = result_dict(r, out);
  d["error"] = error.empty() ? py::object(py::none()) : py::object(py::str(error));
  d["interrupted"] = interrupted;
  return d;
}

// Paper T's glide-ratio analysis: steady.csv's columns as arrays (and the
// CLI's files in `out`).
py::dict steady(const PyScenario& s, const fs::path& out_dir) {
  fs::path out = out_dir;
  if (out.empty()) out = fs::temp_directory_path() / ("kitewake-python-" + std::to_string(::getpid())) / "steady";
  SteadyTable t;
  {
    py::gil_scoped_release release;
    prepare_output_directory(out);
    run_steady(*s.scenario, out, Stage::run, &t);
  }
  py::dict d;
  for (std::size_t c = 0; c < t.columns.size(); ++c) {
    std::vector<double> col;
    for (const auto& r : t.rows) col.push_back(r[c]);
    d[py::str(t.columns[c])] = vector(col);
  }
  d["out"] = out;
  return d;
}

// (n, 3) points in, (n, 3) induced velocities out: probe_velocities, as
// `kitewake probe` computes them.
py::array_t<double> probe(const PyScenario& s, const py::array_t<double, py::array::c_style | py::array::forcecast>& p) {
  if (p.ndim() != 2 || p.shape(1) != 3) throw InputError("probe: points must be an (n, 3) array");
  const auto v = p.unchecked<2>();
  std::vector<Vec3<double>> points(static_cast<std::size_t>(p.shape(0)));
  for (py::ssize_t i = 0; i < p.shape(0); ++i) points[static_cast<std::size_t>(i)] = {v(i, 0), v(i, 1), v(i, 2)};
  std::vector<Vec3<double>> u;
  {
    py::gil_scoped_release release;
    u = probe_velocities(*s.scenario, points);
  }
  py::array_t<double> out({p.shape(0), py::ssize_t{3}});
  auto o = out.mutable_unchecked<2>();
  for (py::ssize_t i = 0; i < p.shape(0); ++i)
    for (int c = 0; c < 3; ++c) o(i, c) = u[static_cast<std::size_t>(i)][c];
  return out;
}

// An element wake made from its plugin and settings, for testing it in
// isolation: one element's velocity per unit wake length at points.
struct PyElementWake {
  std::shared_ptr<Scenario> scenario;  // keeps the plugin library loaded
  std::shared_ptr<const ElementWakeModel> model;
};

PyElementWake element_wake(const py::dict& settings, const std::vector<fs::path>& plugin_path) {
  py::dict root;
  root["wake"] = settings;
  const PyScenario s = from_dict(root, fs::path(), "<wake>.yaml", plugin_path);
  auto model = s.scenario->registry->create_as<ElementWakeModel>(s.scenario->root.get_component("wake"),
                                                                 ComponentKind::wake, "element wake");
  return {s.scenario, model};
}

AgeUnit age_unit(const std::string& u) {
  if (u == "s" || u == "seconds") return AgeUnit::seconds;
  if (u == "T" || u == "periods") return AgeUnit::periods;
  throw InputError("unit: '" + u + "' is not s (seconds) or T (periods)");
}

// points (n, 3), elements (m, 11): position (3), circulation, normal (3),
// chord (3), width; returns (n, m, 3): element j's velocity at point i.
py::array_t<double> element_velocities(const PyElementWake& w,
                                       const py::array_t<double, py::array::c_style | py::array::forcecast>& points,
                                       const py::array_t<double, py::array::c_style | py::array::forcecast>& elements,
                                       double age, bool own_wake, const std::string& unit) {
  if (points.ndim() != 2 || points.shape(1) != 3) throw InputError("element_velocities: points must be (n, 3)");
  if (elements.ndim() != 2 || elements.shape(1) != 11)
    throw InputError("element_velocities: elements must be (m, 11): x, y, z, gamma, nx, ny, nz, cx, cy, cz, width");
  const auto p = points.unchecked<2>();
  const auto e = elements.unchecked<2>();
  const ElementTag tag{age, own_wake, age_unit(unit)};
  const py::ssize_t n = points.shape(0), m = elements.shape(0);
  py::array_t<double> out({n, m, py::ssize_t{3}});
  auto o = out.mutable_unchecked<3>();
  {
    py::gil_scoped_release release;
    for (py::ssize_t j = 0; j < m; ++j) {
      const WakeElement<double> el{{e(j, 0), e(j, 1), e(j, 2)},    e(j, 3), {e(j, 4), e(j, 5), e(j, 6)},
                                   {e(j, 7), e(j, 8), e(j, 9)}, e(j, 10)};
      for (py::ssize_t i = 0; i < n; ++i) {
        const Vec3<double> u = w.model->element_velocity({p(i, 0), p(i, 1), p(i, 2)}, el, tag);
        for (int c = 0; c < 3; ++c) o(i, j, c) = u[c];
      }
    }
  }
  return out;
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
  m.def("steady", &steady, py::arg("scenario"), py::arg("out") = fs::path(),
        "Paper T's glide-ratio analysis of the scenario's `steady:` section: a dict of arrays by steady.csv's "
        "columns (CL, G_straight, G_explicit, G_implicit, G_implicit_exact, G_gaunaa, lambda0_implicit, a_z, a_r) "
        "and out.");
  m.def("probe", &probe, py::arg("scenario"), py::arg("points"),
        "The induced velocity of the scenario's `probe:` wake at points (n, 3): an (n, 3) array, as `kitewake probe`.");
  py::class_<PyElementWake>(m, "ElementWake", "An element wake plugin, alone (kitewake.element_wake).")
      .def("element_velocities", &element_velocities, py::arg("points"), py::arg("elements"), py::arg("age"),
           py::arg("own_wake") = false, py::arg("unit") = std::string("s"),
           "Velocity per unit wake length of each element (m, 11: x, y, z, gamma, nx, ny, nz, cx, cy, cz, width) at "
           "each point (n, 3), for elements of one age (in `unit`: s or T) and origin: an (n, m, 3) array.")
      .def("form", [](const PyElementWake& w, double age, bool own, const std::string& unit) {
            const ElementForm f = w.model->element_form(ElementTag{age, own, age_unit(unit)});
            return f == ElementForm::loop ? "loop" : f == ElementForm::dipole ? "dipole" : "ignored";
          }, py::arg("age"), py::arg("own_wake") = false, py::arg("unit") = std::string("s"),
           "The form the model gives an element of this age and origin: loop, dipole or ignored.");
  m.def("element_wake", &element_wake, py::arg("settings"), py::arg("plugin_path") = none,
        "An element wake from its settings, e.g. {'type': 'hybrid', 'core_radius': 2}, validated like a scenario's "
        "`wake:`.");
  m.def("optimize", &optimize, py::arg("scenario"), py::arg("out") = fs::path(), py::arg("progress") = py::none(),
        "Run the scenario's `optimize:` section. Returns a dict: status, summary (summary.json), trajectory "
        "(NumPy arrays: time, x, u, z, w, outputs by node), names, solution (every NLP variable: a warm start), "
        "out (the directory with the CLI's files; default a temporary one), error (the reason of a failed "
        "solve, else None) and interrupted. progress(step, iteration, objective, infeasibility) is called at every "
        "solver iteration (return False to stop); Ctrl-C stops the solve and returns its last iterate.");
}
