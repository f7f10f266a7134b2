// Fuzz target: the Python module's dict scenario (kitewake.from_dict). The
// input is a scenario's text, read by Python's YAML reader into the dict a
// script would build, and then changed where the input's last bytes say into
// what only Python holds: tuples, bytes, sets, NumPy numbers and arrays,
// NaN, non-string keys, a dict that contains itself. For any input
// from_dict returns a scenario or raises kitewake.InputError whose every
// line starts with the file the dict stands for; any other exception (a
// TypeError from a value JSON cannot hold, say), a crash or a sanitizer
// report is a finding. (kitewake.check runs the same code as the scenario
// target once the dict is a scenario; this target stops at the dict.)
#include <pybind11/embed.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "fuzz_support.hpp"

namespace py = pybind11;

namespace {

// The dict a script would build from `text`, with Python's own kinds where
// `choices` say; None when the text is not a YAML mapping.
constexpr const char* kBuildDict = R"(
import math
import numpy
import yaml

def fuzzed_dict(text, choices):
    try:
        d = yaml.safe_load(text)
    except Exception:
        return None
    if not isinstance(d, dict):
        return None
    turn = [0]
    def choice():
        if not choices:
            return 0
        turn[0] += 1
        return choices[turn[0] % len(choices)] % 24
    def change(v):
        c = choice()
        if isinstance(v, dict):
            out = {}
            for k, x in v.items():
                kc = choice()
                key = (k, 1) if kc == 1 else (len(out) if kc == 2 else k)
                out[key] = change(x)
            if c == 3:
                out["again"] = out
            return out
        if isinstance(v, list):
            items = [change(x) for x in v]
            return {4: tuple(items), 5: numpy.array(items, dtype=object), 6: set(map(repr, items))}.get(c, items)
        if isinstance(v, bool):
            return numpy.bool_(v) if c == 7 else v
        if isinstance(v, int):
            return {8: numpy.int64(v % 2**63), 9: 10**400, 10: float(v)}.get(c, v)
        if isinstance(v, float):
            return {11: numpy.float64(v), 12: math.nan, 13: -math.inf, 14: numpy.array([v, v])}.get(c, v)
        if isinstance(v, str):
            return {15: v.encode(), 16: numpy.str_(v), 17: bytearray(v.encode())}.get(c, v)
        return v
    return change(d)
)";

struct Python {
  py::scoped_interpreter interpreter;
  py::object fuzzed_dict, from_dict, input_error;
  Python() {
    py::module_::import("sys").attr("path").attr("insert")(0, KITEWAKE_FUZZ_PYTHON_DIR);
    py::dict scope;
    py::exec(kBuildDict, scope);
    fuzzed_dict = scope["fuzzed_dict"];
    const py::module_ kitewake = py::module_::import("kitewake");
    from_dict = kitewake.attr("from_dict");
    input_error = kitewake.attr("InputError");
  }
};

Python& python() {
  static Python* p = new Python();  // never torn down: the interpreter lives as long as the process
  return *p;
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  kitewake::fuzz::hold_plugins_loaded();
  python();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Python& p = python();
  // The last 16 bytes choose the changes; the rest is the text.
  const std::size_t n = size > 16 ? size - 16 : 0;
  const py::object d = p.fuzzed_dict(py::bytes(reinterpret_cast<const char*>(data), n).attr("decode")("utf-8", "replace"),
                                     py::bytes(reinterpret_cast<const char*>(data) + n, size - n));
  if (d.is_none()) return 0;
  try {
    p.from_dict(d, py::arg("base_dir") = KITEWAKE_FUZZ_MODELS_DIR, py::arg("name") = "fuzzed_dict.yaml");
  } catch (py::error_already_set& e) {
    if (!e.matches(p.input_error)) {
      std::fprintf(stderr, "from_dict raised what is not an InputError:\n%s\n", e.what());
      std::abort();
    }
    kitewake::fuzz::require_located(py::str(e.value()).cast<std::string>());
  }
  return 0;
}
