# Warm start from the NI optimum written by cli.optimize_ni_reproduces_table4:
# the solution file is a starting point, so Ipopt needs only a few iterations.
dynamics: {type: dual_kite, fictitious_forces: true}
solver: {type: ipopt, print_level: 0}
optimize:
  phase_fix: dq0.y
  warm_start: ../../../optimize_ni/solution.json
