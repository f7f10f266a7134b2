# A warm-start file that does not exist: check names the key's place
# (found by the scenario fuzz target, tests/fuzz).
dynamics: {type: dual_kite, fictitious_forces: true}
solver: {type: ipopt, print_level: 0}
optimize:
  phase_fix: dq0.y
  warm_start: no_such_solution.json
