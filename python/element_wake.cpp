// One element wake plugin alone: its element velocities over arrays of
// points and elements, and their exact derivatives.

#include "kitewake/core/dense_jacobian.hpp"
#include "kitewake/core/error.hpp"
#include "kitewake/interfaces/wake_model.hpp"
#include "kitewake/plugin/registry.hpp"
#include "module_support.hpp"

namespace kitewake::python {

namespace {

// An element wake made from its plugin and settings, for testing it in
// isolation: one element's velocity per unit wake length at points.
using PyElementWake = PyComponent<ElementWakeModel>;

PyElementWake element_wake(const py::dict& settings, const std::vector<fs::path>& plugin_path) {
  return component_from_dict<ElementWakeModel>(settings, "wake", ComponentKind::wake, "element wake", plugin_path);
}

AgeUnit age_unit(const std::string& u) {
  if (u == "s" || u == "seconds") return AgeUnit::seconds;
  if (u == "T" || u == "periods") return AgeUnit::periods;
  throw InputError("unit: '" + u + "' is not s (seconds) or T (periods)");
}

// The elements' age in seconds (WakeElement::age) for a model that reads
// it: an age given in periods cannot be converted without T.
double age_in_seconds(const ElementWakeModel& model, double age, AgeUnit unit) {
  if (unit == AgeUnit::seconds) return age;
  if (model.reads_element_age())
    throw InputError("unit: the model's elements change with their age in seconds (a core that grows); give the "
                     "age in s, not in periods T");
  return 0.0;
}

void check_element_arrays(const py::array& points, const py::array& elements, const std::string& call) {
  if (points.ndim() != 2 || points.shape(1) != 3) throw InputError(call + ": points must be (n, 3)");
  if (elements.ndim() != 2 || elements.shape(1) != 11)
    throw InputError(call + ": elements must be (m, 11): x, y, z, gamma, nx, ny, nz, cx, cy, cz, width");
}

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
  const double seconds = age_in_seconds(*w.model, age, tag.unit);
  const py::ssize_t n = points.shape(0), m = elements.shape(0);
  py::array_t<double> out({n, m, py::ssize_t{3}});
  auto o = out.mutable_unchecked<3>();
  {
    py::gil_scoped_release release;
    for (py::ssize_t j = 0; j < m; ++j) {
      const WakeElement<double> el{{e(j, 0), e(j, 1), e(j, 2)},    e(j, 3), {e(j, 4), e(j, 5), e(j, 6)},
                                   {e(j, 7), e(j, 8), e(j, 9)}, e(j, 10), seconds};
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
  double age_seconds;
  bool carried;
  template <class S>
  std::vector<S> operator()(std::span<const S> in) const {
    const Vec3<S> at{in[0], in[1], in[2]};
    const WakeElement<S> el{{in[3], in[4], in[5]}, in[6],           {in[7], in[8], in[9]}, {in[10], in[11], in[12]},
                            in[13],                 S(age_seconds)};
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
  const ElementTag tag{age, own_wake, age_unit(unit)};
  const ElementVelocityFunction f{*w.model, tag, age_in_seconds(*w.model, age, tag.unit), !carried.empty()};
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

}  // namespace

void register_element_wake(py::module_& m) {
  const std::vector<fs::path> none;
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
  m.def("element_wake", &element_wake, py::arg("settings"), py::arg("plugin_path") = none,
        "An element wake from its settings, e.g. {'type': 'hybrid', 'core_radius': 2}, validated like a scenario's "
        "`wake:`.");
}

}  // namespace kitewake::python
