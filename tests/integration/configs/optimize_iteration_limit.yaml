# Too few iterations: the run fails (exit 1) but keeps its last iterate.
dynamics: {type: dual_kite, fictitious_forces: true}
solver: {type: ipopt, max_iter: 3, print_level: 0}
optimize:
  phase_fix: dq0.y
