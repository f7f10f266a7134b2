// A Python module with a data race planted in it: two Python threads call
// bump() at once, the GIL released, and both write one counter.
// tests/sanitizers/threads.sh builds it and requires ThreadSanitizer to
// report the race before it trusts a clean run of kitewake's threaded tests
// in the same setup (the preloaded runtime, Debian's python3).
#include <pybind11/pybind11.h>

namespace {
long counter = 0;
}

PYBIND11_MODULE(planted_race, m) {
  m.def("bump", [] {
    pybind11::gil_scoped_release unlocked;
    // Long enough for the two threads' loops to overlap.
    for (int i = 0; i < 20000000; ++i) counter = counter + 1;
  });
}
