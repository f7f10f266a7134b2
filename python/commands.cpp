// The commands as functions returning results: optimize, simulate, steady
// and probe, each also writing the CLI's files to its output directory.

#include "kitewake/commands/optimize.hpp"
#include "kitewake/commands/probe.hpp"
#include "kitewake/commands/simulate.hpp"
#include "kitewake/commands/steady.hpp"
#include "kitewake/core/atomic_file.hpp"
#include "kitewake/core/error.hpp"
#include "module_support.hpp"

namespace kitewake::python {

namespace {

// The caller's directory, else a new one of its own (independent runs in
// threads must not share one).
// (None, not an empty path: pathlib makes "" the working directory.)
fs::path output_directory(const py::object& given, const std::string& command) {
  if (!given.is_none()) return given.cast<fs::path>();
  const std::string dir =
      py::module_::import("tempfile").attr("mkdtemp")(py::arg("prefix") = "kitewake-" + command + "-").cast<std::string>();
  return fs::path(dir);
}

// solution.json's contents, its vectors as arrays.
py::dict solution_dict(const std::string& solution_json) {
  py::dict sol = json_loads(solution_json);
  for (const char* k : {"values", "lambda", "z_lower", "z_upper", "constraint_values"})
    if (sol.contains(k)) sol[k] = py::array_t<double>(sol[k]);
  return sol;
}

// A warm start from Python: an optimize result or its "solution" (lists or
// arrays), as the solution it holds.
OcpSolution solution_of(const py::object& warm) {
  py::object sol = warm;
  if (py::isinstance<py::dict>(warm) && warm.cast<py::dict>().contains("solution") &&
      !warm.cast<py::dict>().contains("values"))
    sol = warm.cast<py::dict>()["solution"];
  if (!py::isinstance<py::dict>(sol))
    throw InputError("optimize: warm_start must be an optimize result or its 'solution' dict");
  const char* expected = "optimize.warm_start: the given solution is not a kitewake solution (names and values, "
                         "equally many: strings and numbers)";
  const py::dict d = sol.cast<py::dict>();
  OcpSolution s;
  try {
    if (!d.contains("names") || !d.contains("values")) throw InputError(expected);
    s.names = d["names"].cast<std::vector<std::string>>();
    s.values = d["values"].cast<std::vector<double>>();
    if (d.contains("objective_reference") && !d["objective_reference"].is_none())
      s.objective_reference = d["objective_reference"].cast<double>();
    if (d.contains("constraint_names") && d.contains("lambda")) {
      s.constraint_names = d["constraint_names"].cast<std::vector<std::string>>();
      s.lambda = d["lambda"].cast<std::vector<double>>();
    }
    if (d.contains("z_lower") && d.contains("z_upper")) {
      s.z_lower = d["z_lower"].cast<std::vector<double>>();
      s.z_upper = d["z_upper"].cast<std::vector<double>>();
    }
    if (d.contains("problem_digest") && d.contains("constraint_values")) {
      s.problem_digest = d["problem_digest"].cast<std::string>();
      s.constraint_values = d["constraint_values"].cast<std::vector<double>>();
    }
  } catch (const py::cast_error&) {
    throw InputError(expected);
  }
  return s;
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
  // optimize.flat_directions: flat_directions.json as a dict, else None.
  d["flat_directions"] = r.flat_directions_json.empty() ? py::object(py::none()) : json_loads(r.flat_directions_json);
  if (!t.elements.empty()) {
    py::dict wake;
    wake["columns"] = std::vector<std::string>(kElementColumns.begin(), kElementColumns.end());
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
  if (!warm_start.is_none()) hooks.warm_start_solution = solution_of(warm_start);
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

}  // namespace

void register_commands(py::module_& m) {
  m.def("steady", &steady, py::arg("scenario"), py::arg("out") = py::none(),
        "Paper T's glide-ratio analysis of the scenario's `steady:` section: a dict of arrays by steady.csv's "
        "columns (CL, G_straight, G_explicit, G_implicit, G_implicit_exact, G_gaunaa, lambda0_implicit, a_z, a_r) "
        "and out.");
  m.def("probe", &probe, py::arg("scenario"), py::arg("points"),
        "The induced velocity of the scenario's `probe:` wake at points (n, 3): an (n, 3) array, as `kitewake probe`.");
  m.def("simulate", &simulate, py::arg("scenario"), py::arg("out") = py::none(),
        "Run the scenario's `simulate:` section. Returns a dict: mode, table (the columns of its CSV file as "
        "arrays), table_file, summary (summary.json), out (the directory with the CLI's files; default a new "
        "temporary one) and error (the reason a time-marching run stopped, with its rows up to then; else None).");
  m.def("optimize", &optimize, py::arg("scenario"), py::arg("out") = py::none(), py::arg("progress") = py::none(),
        py::arg("warm_start") = py::none(),
        "Run the scenario's `optimize:` section. Returns a dict: status, summary (summary.json), trajectory "
        "(NumPy arrays: time, x, u, z, w, outputs by node), wake (the lifted elements: elements (wings, shedding "
        "points, 13), columns, shed_time, width; None without an element wake), names, solution (solution.json: "
        "every NLP variable and the multipliers), flat_directions (flat_directions.json with optimize.flat_directions, "
        "else None), out (the directory with the CLI's files; default a new temporary "
        "one), error (the reason of a failed solve, else None) and interrupted. progress(step, iteration, objective, "
        "infeasibility) is called at every solver iteration (return False to stop); Ctrl-C stops the solve and "
        "returns its last iterate. warm_start: an earlier result (or its solution) to start from instead of the "
        "homotopy, as optimize.warm_start's file.");
}

}  // namespace kitewake::python
