# A small NI problem (N = 2, d = 2) solved with NLopt's SLSQP through the same
# interface as Ipopt; cli.optimize_small_nlopt_agrees_with_ipopt compares the optima.
dynamics:
  type: dual_kite
  fictitious_forces: true
solver:
  type: nlopt
  algorithm: slsqp
  max_eval: 3000
  constraint_tol: 1.0e-6
  ftol_rel: 1.0e-9
  xtol_rel: 1.0e-7
optimize:
  intervals: 2
  degree: 2
  phase_fix: dq0.y
