// A scenario dict as the text of the file it stands for. JSON is YAML, so the
// dict goes through the same loader and errors as a file; what JSON cannot
// hold (a bytes or set value, a tuple key, a dict that contains itself) is
// refused here with its key path, not with a TypeError that names no key.

#include <fmt/format.h>

#include <algorithm>

#include "kitewake/core/error.hpp"
#include "module_support.hpp"

namespace kitewake::python {

namespace {

// Nested deeper than this is not a scenario (and would exhaust the stack).
constexpr int kMaxDepth = 64;

struct PlainWalk {
  const fs::path& file;
  std::vector<PyObject*> open;  // the containers being walked: a cycle comes back to one

  [[noreturn]] void refuse(const std::string& path, const std::string& reason) const {
    throw InputError(fmt::format("{}: {}: {}", file.string(), path.empty() ? "the scenario" : path, reason));
  }

  static std::string type_name(py::handle v) { return py::str(py::type::handle_of(v).attr("__name__")); }
  // Its repr, cut to 40 characters (characters, not bytes: the message stays UTF-8).
  static std::string shown(py::handle v) { return py::str(py::repr(v)[py::slice(0, 40, 1)]); }

  // `v` as strings, numbers, booleans, None, lists and dicts with string keys.
  py::object plain(py::handle v, const std::string& path) {
    if (v.is_none() || py::isinstance<py::bool_>(v) || py::isinstance<py::int_>(v) ||
        py::isinstance<py::float_>(v) || py::isinstance<py::str>(v))
      return py::reinterpret_borrow<py::object>(v);
    const bool mapping = py::isinstance<py::dict>(v);
    if (mapping || py::isinstance<py::list>(v) || py::isinstance<py::tuple>(v)) {
      if (std::find(open.begin(), open.end(), v.ptr()) != open.end())
        refuse(path, fmt::format("this {} contains itself", type_name(v)));
      if (open.size() >= kMaxDepth) refuse(path, fmt::format("nested deeper than {} levels", kMaxDepth));
      open.push_back(v.ptr());
      py::object out;
      if (mapping) {
        py::dict d;
        for (const auto& [key, value] : py::reinterpret_borrow<py::dict>(v)) {
          if (!py::isinstance<py::str>(key))
            refuse(path, fmt::format("a key of type {} ({}); a scenario's keys are strings", type_name(key),
                                     shown(key)));
          const std::string name = key.cast<std::string>();
          d[key] = plain(value, path.empty() ? name : path + "." + name);
        }
        out = std::move(d);
      } else {
        py::list l;
        std::size_t i = 0;
        for (const auto& item : v) l.append(plain(item, fmt::format("{}[{}]", path, i++)));
        out = std::move(l);
      }
      open.pop_back();
      return out;
    }
    // NumPy arrays and numbers: their values as Python's.
    if (py::hasattr(v, "tolist") && py::hasattr(v, "dtype")) return plain(v.attr("tolist")(), path);
    refuse(path, fmt::format("a value of type {}; a scenario holds strings, numbers, booleans, None, lists and "
                             "dicts (NumPy arrays and numbers too)", type_name(v)));
  }
};

}  // namespace

std::string scenario_text(const py::dict& d, const fs::path& file) {
  PlainWalk walk{file, {}};
  const py::object plain = walk.plain(d, "");
  return py::module_::import("json").attr("dumps")(plain, py::arg("indent") = 1).cast<std::string>();
}

}  // namespace kitewake::python
