// kitewake.InputError and kitewake.RunError, and the translation of the
// framework's exceptions into them.

#include <regex>

#include "kitewake/core/error.hpp"
#include "module_support.hpp"

namespace kitewake::python {

namespace {

py::object input_error_type, run_error_type;

// A message as Python text: bytes that are not UTF-8 (a Latin-1 file's value
// quoted in an error) become U+FFFD, not a UnicodeDecodeError in its place.
py::str message_text(const std::string& what) {
  return py::reinterpret_steal<py::str>(PyUnicode_DecodeUTF8(what.data(), static_cast<Py_ssize_t>(what.size()), "replace"));
}

// "file:line:column: key: reason" (the loader's form) into the exception's
// attributes; the parts a message lacks are None.
void raise_input_error(const InputError& e) {
  const std::string what = e.what();
  const std::string first = what.substr(0, what.find('\n'));
  py::object err = input_error_type(message_text(what));
  err.attr("file") = py::none();
  err.attr("line") = py::none();
  err.attr("column") = py::none();
  err.attr("key") = py::none();
  static const std::regex located(R"(^(.*?):(\d+):(\d+): (?:([A-Za-z_][\w.\[\]]*): )?)");
  static const std::regex file_only(R"(^([^:\s][^:]*\.ya?ml): (?:([A-Za-z_][\w.\[\]]*): )?)");
  std::smatch m;
  if (std::regex_search(first, m, located)) {
    err.attr("file") = m[1].str();
    err.attr("line") = std::stoi(m[2].str());
    err.attr("column") = std::stoi(m[3].str());
    if (m[4].matched) err.attr("key") = m[4].str();
  } else if (std::regex_search(first, m, file_only)) {
    err.attr("file") = m[1].str();
    if (m[2].matched) err.attr("key") = m[2].str();
  }
  PyErr_SetObject(input_error_type.ptr(), err.ptr());
}

}  // namespace

void register_errors(py::module_& m) {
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
      PyErr_SetObject(run_error_type.ptr(), message_text(e.what()).ptr());
    }
  });

}

}  // namespace kitewake::python
