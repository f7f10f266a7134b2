# A small NI problem (N = 2, d = 2) solved with Ipopt, for comparison with
# optimize_small_nlopt.yaml; cli.optimize_small_nlopt_agrees_with_ipopt compares the optima.
dynamics:
  type: dual_kite
  fictitious_forces: true
# Ipopt's monotone barrier update here: with the adaptive one (the plugin's
# default) Ipopt finds a nearby, slightly better local optimum (3501088.8 N)
# than SLSQP (3500986.3 N), and the comparison would be between two optima.
solver: {type: ipopt, print_level: 0, mu_strategy: monotone}
optimize:
  intervals: 2
  degree: 2
  phase_fix: dq0.y
