# A small NI problem (N = 2, d = 2) solved with Ipopt, for comparison with
# optimize_small_nlopt.yaml; cli.optimize_small_nlopt_agrees_with_ipopt compares the optima.
dynamics:
  type: dual_kite
  fictitious_forces: true
solver: {type: ipopt, print_level: 0}
optimize:
  intervals: 2
  degree: 2
  phase_fix: dq0.y
