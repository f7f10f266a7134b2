// One kite model plugin alone: its layout, the DAE's residual, path
// constraints and outputs at given arguments, and their exact Jacobians.

#include <cmath>

#include "kitewake/core/dense_jacobian.hpp"
#include "kitewake/core/error.hpp"
#include "kitewake/interfaces/kite_dynamics.hpp"
#include "kitewake/plugin/registry.hpp"
#include "module_support.hpp"

namespace kitewake::python {

namespace {

// "call: argument: ", the start of a message about an argument.
std::string fmt_arg(const std::string& call, const char* arg) { return call + ": " + arg + ": "; }

// A kite model made from its plugin and settings, for testing it in
// isolation: the DAE's residual, path constraints and outputs at given
// arguments, and their exact Jacobians.
using PyDynamics = PyComponent<KiteDynamics>;

PyDynamics dynamics(const py::dict& settings, const std::vector<fs::path>& plugin_path) {
  return component_from_dict<KiteDynamics>(settings, "dynamics", ComponentKind::dynamics, "kite dynamics",
                                           plugin_path);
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

}  // namespace

void register_dynamics(py::module_& m) {
  const std::vector<fs::path> none;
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
}

}  // namespace kitewake::python
