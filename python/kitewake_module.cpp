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

#include <filesystem>
#include <memory>
#include <regex>
#include <string>
#include <vector>

#include "kitewake/commands/command_table.hpp"
#include "kitewake/commands/optimize.hpp"
#include "kitewake/commands/probe.hpp"
#include "kitewake/commands/simulate.hpp"
#include "kitewake/commands/steady.hpp"
#include "kitewake/interfaces/kite_dynamics.hpp"
#include "kitewake/interfaces/wake_model.hpp"
#include "kitewake/core/atomic_file.hpp"
#include "kitewake/core/dense_jacobian.hpp"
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

// The caller's directory, else a new one of its own (independent runs in
// threads must not share one).
// (None, not an empty path: pathlib makes "" the working directory.)
fs::path output_directory(const py::object& given, const std::string& command) {
  if (!given.is_none()) return given.cast<fs::path>();
  const std::string dir =
      py::module_::import("tempfile").attr("mkdtemp")(py::arg("prefix") = "kitewake-" + command + "-").cast<std::string>();
  return fs::path(dir);
}

// A table's columns as arrays, by name.
py::dict columns_of(const NumberTable& t) {
  py::dict d;
  for (std::size_t c = 0; c < t.columns.size(); ++c) {
    std::vector<double> col;
    for (const auto& r : t.rows) col.push_back(r[c]);
    d[py::str(t.columns[c])] = vector(col);
  }
  return d;
}

py::object json_loads(const std::string& text) { return py::module_::import("json").attr("loads")(text); }

// solution.json's contents, its vectors as arrays.
py::dict solution_dict(const std::string& solution_json) {
  py::dict sol = json_loads(solution_json);
  for (const char* k : {"values", "lambda", "z_lower", "z_upper"})
    if (sol.contains(k)) sol[k] = py::array_t<double>(sol[k]);
  return sol;
}

// A warm start from Python: an optimize result or its "solution" (arrays
// allowed), as solution.json's text.
std::string solution_text(const py::object& warm) {
  py::object sol = warm;
  if (py::isinstance<py::dict>(warm) && warm.cast<py::dict>().contains("solution") &&
      !warm.cast<py::dict>().contains("values"))
    sol = warm.cast<py::dict>()["solution"];
  if (!py::isinstance<py::dict>(sol))
    throw InputError("optimize: warm_start must be an optimize result or its 'solution' dict");
  py::dict plain;
  for (auto [k, v] : sol.cast<py::dict>())
    plain[k] = py::hasattr(v, "tolist") ? v.attr("tolist")() : py::reinterpret_borrow<py::object>(v);
  return py::module_::import("json").attr("dumps")(plain).cast<std::string>();
}

// Rows of equal length into a (wings, rows, columns) float64 array.
py::array_t<double> cube(const std::vector<std::vector<std::vector<double>>>& v) {
  const std::size_t a = v.size(), b = a ? v[0].size() : 0, c = b ? v[0][0].size() : 0;
  py::array_t<double> out({a, b, c});
  auto o = out.mutable_unchecked<3>();
  for (std::size_t i = 0; i < a; ++i)
    for (std::size_t j = 0; j < b; ++j)
      for (std::size_t k = 0; k < c; ++k) o(i, j, k) = v[i][j][k];
  return out;
}

py::dict result_dict(const OptimizeResult& r, const fs::path& out) {
  py::dict d;
  d["status"] = r.status;
  d["summary"] = json_loads(r.summary_json);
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
  if (!t.elements.empty()) {
    py::dict wake;
    wake["columns"] = std::vector<std::string>{"p.x", "p.y", "p.z", "strength", "n.x", "n.y", "n.z",
                                               "c.x", "c.y", "c.z", "D.x", "D.y", "D.z"};
    wake["elements"] = cube(t.elements);
    wake["shed_time"] = vector(t.shed_time);
    wake["width"] = vector(t.element_width);
    d["wake"] = wake;
  } else {
    d["wake"] = py::none();
  }
  py::dict names;
  names["states"] = r.state_names;
  names["controls"] = r.control_names;
  names["algebraics"] = r.algebraic_names;
  names["parameters"] = r.parameter_names;
  names["outputs"] = r.output_names;
  d["names"] = names;
  d["solution"] = solution_dict(r.solution_json);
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
py::dict optimize(const PyScenario& s, const py::object& out_dir, const py::object& progress,
                  const py::object& warm_start) {
  const fs::path out = output_directory(out_dir, "optimize");
  OptimizeResult r;
  std::string error;
  bool interrupted = false;
  std::unique_ptr<py::error_already_set> callback_error;  // destroyed with the GIL held (below)
  OptimizeHooks hooks;
  hooks.result = &r;
  if (!warm_start.is_none()) hooks.warm_start_solution = solution_text(warm_start);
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
py::dict steady(const PyScenario& s, const py::object& out_dir) {
  const fs::path out = output_directory(out_dir, "steady");
  NumberTable t;
  {
    py::gil_scoped_release release;
    prepare_output_directory(out);
    run_steady(*s.scenario, out, Stage::run, &t);
  }
  py::dict d = columns_of(t);
  d["out"] = out;
  return d;
}

// The scenario's `simulate:` mode: its table's columns as arrays, the
// summary, the file the table is in; a time-marching run that fails part way
// returns its rows up to then with the reason in "error".
py::dict simulate(const PyScenario& s, const py::object& out_dir) {
  const fs::path out = output_directory(out_dir, "simulate");
  SimulateResult r;
  std::string error;
  {
    py::gil_scoped_release release;
    prepare_output_directory(out);
    try {
      run_simulate(*s.scenario, out, Stage::run, &r);
    } catch (const RunError& e) {
      if (r.mode.empty()) throw;
      error = e.what();
    }
  }
  py::dict d;
  d["mode"] = r.mode;
  d["table"] = columns_of(r.table);
  d["table_file"] = r.table_file;
  d["summary"] = json_loads(r.summary_json);
  d["out"] = out;
  d["error"] = error.empty() ? py::object(py::none()) : py::object(py::str(error));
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

void check_element_arrays(const py::array& points, const py::array& elements, const std::string& call) {
  if (points.ndim() != 2 || points.shape(1) != 3) throw InputError(call + ": points must be (n, 3)");
  if (elements.ndim() != 2 || elements.shape(1) != 11)
    throw InputError(call + ": elements must be (m, 11): x, y, z, gamma, nx, ny, nz, cx, cy, cz, width");
}

std::string fmt_arg(const std::string& call, const char* arg) { return call + ": " + arg + ": "; }

// points (n, 3), elements (m, 11): position (3), circulation, normal (3),
// chord (3), width; returns (n, m, 3): element j's velocity at point i.
py::array_t<double> element_velocities(const PyElementWake& w,
                                       const py::array_t<double, py::array::c_style | py::array::forcecast>& points,
                                       const py::array_t<double, py::array::c_style | py::array::forcecast>& elements,
                                       double age, bool own_wake, const std::string& unit) {
  check_element_arrays(points, elements, "element_velocities");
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

// One element's velocity, d by the point (3), the element (11, in the
// columns of element_velocities) and the model's carried settings: the
// function the Jacobians below differentiate.
struct ElementVelocityFunction {
  const ElementWakeModel& model;
  ElementTag tag;
  bool carried;
  template <class S>
  std::vector<S> operator()(std::span<const S> in) const {
    const Vec3<S> at{in[0], in[1], in[2]};
    const WakeElement<S> el{{in[3], in[4], in[5]}, in[6], {in[7], in[8], in[9]}, {in[10], in[11], in[12]}, in[13]};
    const Vec3<S> u = carried ? model.element_velocity(at, el, tag, in.subspan(14)) : model.element_velocity(at, el, tag);
    return {u.x, u.y, u.z};
  }
};

// The velocities of element_velocities and their exact derivatives (forward
// mode through the plugin's own templates): (n, m, 3) and (n, m, 3, 14 + c)
// by the point, the element's 11 columns and the c carried settings at their
// values.
py::dict element_velocity_jacobians(const PyElementWake& w,
                                    const py::array_t<double, py::array::c_style | py::array::forcecast>& points,
                                    const py::array_t<double, py::array::c_style | py::array::forcecast>& elements,
                                    double age, bool own_wake, const std::string& unit) {
  check_element_arrays(points, elements, "element_velocity_jacobians");
  const auto p = points.unchecked<2>();
  const auto e = elements.unchecked<2>();
  const auto carried = w.model->carried_settings();
  const ElementVelocityFunction f{*w.model, ElementTag{age, own_wake, age_unit(unit)}, !carried.empty()};
  const py::ssize_t n = points.shape(0), m = elements.shape(0), k = 14 + static_cast<py::ssize_t>(carried.size());
  py::array_t<double> value({n, m, py::ssize_t{3}});
  py::array_t<double> jac({n, m, py::ssize_t{3}, k});
  auto v = value.mutable_unchecked<3>();
  auto J = jac.mutable_unchecked<4>();
  {
    py::gil_scoped_release release;
    std::vector<double> in(static_cast<std::size_t>(k)), u;
    for (std::size_t c = 0; c < carried.size(); ++c) in[14 + c] = carried[c].value;
    for (py::ssize_t j = 0; j < m; ++j)
      for (py::ssize_t i = 0; i < n; ++i) {
        for (int c = 0; c < 3; ++c) in[c] = p(i, c);
        for (int c = 0; c < 11; ++c) in[3 + c] = e(j, c);
        const auto rows = dense_jacobian(f, std::span<const double>(in), u);
        for (int r = 0; r < 3; ++r) {
          v(i, j, r) = u[r];
          for (py::ssize_t c = 0; c < k; ++c) J(i, j, r, c) = rows[r][c];
        }
      }
  }
  std::vector<std::string> inputs{"at.x", "at.y", "at.z", "x", "y", "z", "gamma", "nx", "ny", "nz", "cx", "cy", "cz", "width"};
  for (const auto& c : carried) inputs.push_back(c.name);
  py::dict d;
  d["velocity"] = value;
  d["jacobian"] = jac;
  d["inputs"] = inputs;
  return d;
}

// A kite model made from its plugin and settings, for testing it in
// isolation: the DAE's residual, path constraints and outputs at given
// arguments, and their exact Jacobians.
struct PyDynamics {
  std::shared_ptr<Scenario> scenario;  // keeps the plugin library loaded
  std::shared_ptr<const KiteDynamics> model;
};

PyDynamics dynamics(const py::dict& settings, const std::vector<fs::path>& plugin_path) {
  py::dict root;
  root["dynamics"] = settings;
  const PyScenario s = from_dict(root, fs::path(), "<dynamics>.yaml", plugin_path);
  return {s.scenario, s.scenario->registry->create_as<KiteDynamics>(s.scenario->root.get_component("dynamics"),
                                                                     ComponentKind::dynamics, "kite dynamics")};
}

enum class DaeOutput { residual, path_constraints, outputs };

// The DAE's arguments in one vector (xdot, x, u, z, theta, w) and one of its
// functions of them: what the Jacobians differentiate.
struct DaeFunction {
  const KiteDynamics& model;
  DaeOutput what;
  double time;
  template <class S>
  std::vector<S> operator()(std::span<const S> in) const {
    const DaeLayout& L = model.layout();
    const std::size_t nx = L.states.size(), nu = L.controls.size(), nz = L.algebraics.size(),
                      nth = L.parameters.size(), nw = L.wings.size();
    DaeArguments<S> a;
    a.time = time;
    std::size_t at = 0;
    auto take = [&](std::size_t count) {
      const auto part = in.subspan(at, count);
      at += count;
      return part;
    };
    a.xdot = take(nx), a.x = take(nx), a.u = take(nu), a.z = take(nz), a.theta = take(nth);
    std::vector<Vec3<S>> w(nw);
    for (auto& wi : w) {
      const auto c = take(3);
      wi = {c[0], c[1], c[2]};
    }
    a.induced = w;
    std::vector<S> out(what == DaeOutput::residual           ? L.residuals.size()
                       : what == DaeOutput::path_constraints ? L.path_constraints.size()
                                                             : L.outputs.size());
    if (what == DaeOutput::residual) model.residual(a, out);
    else if (what == DaeOutput::path_constraints) model.path_constraints(a, out);
    else model.outputs(a, out);
    return out;
  }
};

const char* const kDaeArguments[] = {"xdot", "x", "u", "z", "theta", "w"};

std::vector<std::size_t> argument_sizes(const DaeLayout& L) {
  return {L.states.size(), L.states.size(), L.controls.size(), L.algebraics.size(), L.parameters.size(),
          3 * L.wings.size()};
}

// The arguments from Python (None: zeros; w as (wings, 3) or flat) into one
// vector, each checked against the layout.
std::vector<double> dae_inputs(const PyDynamics& d, const std::string& call, const std::vector<py::object>& args) {
  const auto sizes = argument_sizes(d.model->layout());
  std::vector<double> in;
  for (std::size_t k = 0; k < sizes.size(); ++k) {
    if (args[k].is_none()) {
      in.insert(in.end(), sizes[k], 0.0);
      continue;
    }
    const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(args[k]);
    if (!a) throw InputError(fmt_arg(call, kDaeArguments[k]) + "expected an array of numbers");
    if (static_cast<std::size_t>(a.size()) != sizes[k])
      throw InputError(fmt_arg(call, kDaeArguments[k]) + std::to_string(a.size()) + " values, the model's layout has " +
                       std::to_string(sizes[k]));
    const double* v = a.data();
    for (py::ssize_t i = 0; i < a.size(); ++i) {
      if (!std::isfinite(v[i]))
        throw InputError(fmt_arg(call, kDaeArguments[k]) + "value " + std::to_string(i) + " is not finite");
      in.push_back(v[i]);
    }
  }
  return in;
}

DaeOutput dae_output(const std::string& of) {
  if (of == "residual") return DaeOutput::residual;
  if (of == "path_constraints") return DaeOutput::path_constraints;
  if (of == "outputs") return DaeOutput::outputs;
  throw InputError("of: '" + of + "' is not residual, path_constraints or outputs");
}

py::array_t<double> dae_evaluate(const PyDynamics& d, const std::string& of, double time,
                                 const std::vector<py::object>& args) {
  const DaeFunction f{*d.model, dae_output(of), time};
  const std::vector<double> in = dae_inputs(d, of, args);
  std::vector<double> out;
  {
    py::gil_scoped_release release;
    out = f.template operator()<double>(std::span<const double>(in));
  }
  return vector(out);
}

// The values and d by each argument: {"value": (r,), "xdot": (r, nx), ...}.
py::dict dae_jacobian(const PyDynamics& d, const std::string& of, double time, const std::vector<py::object>& args) {
  const DaeFunction f{*d.model, dae_output(of), time};
  const std::vector<double> in = dae_inputs(d, "jacobian", args);
  std::vector<double> value;
  std::vector<std::vector<double>> J;
  {
    py::gil_scoped_release release;
    J = dense_jacobian(f, std::span<const double>(in), value);
  }
  py::dict out;
  out["value"] = vector(value);
  const auto sizes = argument_sizes(d.model->layout());
  std::size_t c0 = 0;
  for (std::size_t k = 0; k < sizes.size(); ++k) {
    py::array_t<double> block({value.size(), sizes[k]});
    auto b = block.mutable_unchecked<2>();
    for (std::size_t r = 0; r < value.size(); ++r)
      for (std::size_t c = 0; c < sizes[k]; ++c) b(r, c) = J[r][c0 + c];
    out[kDaeArguments[k]] = block;
    c0 += sizes[k];
  }
  return out;
}

py::dict variables_dict(const std::vector<VariableInfo>& v) {
  py::dict d;
  std::vector<std::string> names, units;
  std::vector<double> lower, upper, nominal, scale;
  for (const auto& i : v)
    names.push_back(i.name), units.push_back(i.unit), lower.push_back(i.lower), upper.push_back(i.upper),
        nominal.push_back(i.nominal), scale.push_back(i.scale);
  d["names"] = names, d["units"] = units;
  d["lower"] = vector(lower), d["upper"] = vector(upper), d["nominal"] = vector(nominal), d["scale"] = vector(scale);
  return d;
}

py::dict layout_dict(const PyDynamics& d) {
  const DaeLayout& L = d.model->layout();
  py::dict out;
  out["states"] = variables_dict(L.states);
  out["controls"] = variables_dict(L.controls);
  out["algebraics"] = variables_dict(L.algebraics);
  out["parameters"] = variables_dict(L.parameters);
  out["residuals"] = L.residuals;
  out["path_constraints"] = L.path_constraints;
  out["outputs"] = L.outputs;
  py::list wings;
  for (const auto& w : L.wings) {
    py::dict wd;
    wd["name"] = w.name, wd["span"] = w.span, wd["aspect_ratio"] = w.aspect_ratio;
    wd["span_efficiency"] = w.span_efficiency;
    wings.append(wd);
  }
  out["wings"] = wings;
  return out;
}

// The model's own periodic guess at `phase` of its loop (None if it has none).
py::object guess(const PyDynamics& d, double phase) {
  const DaeLayout& L = d.model->layout();
  std::vector<double> x(L.states.size()), u(L.controls.size()), z(L.algebraics.size()), th(L.parameters.size());
  if (!d.model->periodic_guess(phase, x, u, z, th)) return py::none();
  py::dict out;
  out["x"] = vector(x), out["u"] = vector(u), out["z"] = vector(z), out["theta"] = vector(th);
  out["period"] = d.model->guess_loop_period();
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
  m.def("steady", &steady, py::arg("scenario"), py::arg("out") = py::none(),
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
           "The form the model gives an element of this age and origin: loop, dipole or ignored.")
      .def("element_velocity_jacobians", &element_velocity_jacobians, py::arg("points"), py::arg("elements"),
           py::arg("age"), py::arg("own_wake") = false, py::arg("unit") = std::string("s"),
           "element_velocities with their exact derivatives (forward mode through the plugin): a dict of velocity "
           "(n, m, 3), jacobian (n, m, 3, 14 + c) and inputs (the names of the last axis: the point's 3, the "
           "element's 11 columns, then the c settings the model carries, at their values).")
      .def("carried_settings", [](const PyElementWake& w) {
            py::list out;
            for (const auto& c : w.model->carried_settings()) {
              py::dict d;
              d["name"] = c.name, d["unit"] = c.unit, d["value"] = c.value;
              out.append(d);
            }
            return out;
          }, "The settings the model's element velocity takes as arguments (name, unit, value).");
  const auto dae_call = [](const char* of) {
    return [of](const PyDynamics& d, const py::object& xdot, const py::object& x, const py::object& u,
                const py::object& z, const py::object& theta, const py::object& w, double time) {
      return dae_evaluate(d, of, time, {xdot, x, u, z, theta, w});
    };
  };
  py::class_<PyDynamics>(m, "Dynamics", "A kite model plugin, alone (kitewake.dynamics).")
      .def_property_readonly("layout", &layout_dict,
                             "Names, units, bounds, nominal values and scales of the states, controls, algebraics "
                             "and parameters; the names of the residuals, path constraints and outputs; the wings.")
      .def("residual", dae_call("residual"), py::arg("xdot") = py::none(), py::arg("x") = py::none(),
           py::arg("u") = py::none(), py::arg("z") = py::none(), py::arg("theta") = py::none(),
           py::arg("w") = py::none(), py::arg("time") = 0.0,
           "F(xdot, x, u, z, theta, w) of paper B Eq. 1 (w: the induced velocity at each wing, (wings, 3)); an "
           "argument left None is zeros.")
      .def("path_constraints", dae_call("path_constraints"), py::arg("xdot") = py::none(), py::arg("x") = py::none(),
           py::arg("u") = py::none(), py::arg("z") = py::none(), py::arg("theta") = py::none(),
           py::arg("w") = py::none(), py::arg("time") = 0.0, "h(...) >= 0, the model's path constraints.")
      .def("outputs", dae_call("outputs"), py::arg("xdot") = py::none(), py::arg("x") = py::none(),
           py::arg("u") = py::none(), py::arg("z") = py::none(), py::arg("theta") = py::none(),
           py::arg("w") = py::none(), py::arg("time") = 0.0, "The model's scalar outputs (layout['outputs']).")
      .def("jacobian",
           [](const PyDynamics& d, const py::object& xdot, const py::object& x, const py::object& u,
              const py::object& z, const py::object& theta, const py::object& w, double time, const std::string& of) {
             return dae_jacobian(d, of, time, {xdot, x, u, z, theta, w});
           },
           py::arg("xdot") = py::none(), py::arg("x") = py::none(), py::arg("u") = py::none(),
           py::arg("z") = py::none(), py::arg("theta") = py::none(), py::arg("w") = py::none(),
           py::arg("time") = 0.0, py::arg("of") = std::string("residual"),
           "The exact Jacobian (forward mode through the plugin) of `of` (residual, path_constraints or outputs): "
           "a dict of value and one (rows, n) block per argument: xdot, x, u, z, theta, w.")
      .def("guess", &guess, py::arg("phase"),
           "The model's periodic guess at phase in [0, 1): x, u, z, theta and the loop's period; None if it has "
           "none.");
  m.def("dynamics", &dynamics, py::arg("settings"), py::arg("plugin_path") = none,
        "A kite model from its settings, e.g. {'type': 'single_kite'}, validated like a scenario's `dynamics:`.");
  m.def("simulate", &simulate, py::arg("scenario"), py::arg("out") = py::none(),
        "Run the scenario's `simulate:` section. Returns a dict: mode, table (the columns of its CSV file as "
        "arrays), table_file, summary (summary.json), out (the directory with the CLI's files; default a new "
        "temporary one) and error (the reason a time-marching run stopped, with its rows up to then; else None).");
  m.def("element_wake", &element_wake, py::arg("settings"), py::arg("plugin_path") = none,
        "An element wake from its settings, e.g. {'type': 'hybrid', 'core_radius': 2}, validated like a scenario's "
        "`wake:`.");
  m.def("optimize", &optimize, py::arg("scenario"), py::arg("out") = py::none(), py::arg("progress") = py::none(),
        py::arg("warm_start") = py::none(),
        "Run the scenario's `optimize:` section. Returns a dict: status, summary (summary.json), trajectory "
        "(NumPy arrays: time, x, u, z, w, outputs by node), wake (the lifted elements: elements (wings, shedding "
        "points, 13), columns, shed_time, width; None without an element wake), names, solution (solution.json: "
        "every NLP variable and the multipliers), out (the directory with the CLI's files; default a new temporary "
        "one), error (the reason of a failed solve, else None) and interrupted. progress(step, iteration, objective, "
        "infeasibility) is called at every solver iteration (return False to stop); Ctrl-C stops the solve and "
        "returns its last iterate. warm_start: an earlier result (or its solution) to start from instead of the "
        "homotopy, as optimize.warm_start's file.");
}
