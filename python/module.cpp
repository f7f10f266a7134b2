// `import kitewake`: scenarios, checks, plugin pages, the commands and single
// components from Python, with the framework's own validation and errors.
// Results come back as dicts and NumPy arrays; solves, simulations and
// kernel sweeps run with the GIL released. One file per part:
//   errors.cpp        InputError, RunError and the translation into them
//   scenarios.cpp     load, from_dict, check, plugins, describe
//   commands.cpp      optimize, simulate, steady, probe
//   element_wake.cpp  element_wake: element velocities and their Jacobians
//   dynamics.cpp      dynamics: a kite model's residual and Jacobians
//
//   import kitewake
//   sc = kitewake.load("models/dual_kite_paper_ni.yaml")
//   r = kitewake.optimize(sc, out="results/ni")
//   r["summary"]["avg_tether_force_N"], r["trajectory"]["x"]   # (nodes, states)
//
// Errors: kitewake.InputError (a ValueError) with .file, .line, .column and
// .key of the first problem; kitewake.RunError (a RuntimeError).

#include "module_support.hpp"

PYBIND11_MODULE(kitewake, m) {
  using namespace kitewake::python;
  m.doc() = "kitewake: wake-aware simulation and optimal control of crosswind kites";
  register_errors(m);
  register_scenarios(m);
  register_commands(m);
  register_element_wake(m);
  register_dynamics(m);
}
