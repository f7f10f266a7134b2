# Paper B's dual-kite case without induction (NI column of Table 4):
# maximize the average main-tether force over a periodic orbit, half-period
# formulation with role reversal (Eq. 60), N = 8 intervals of Radau degree 4.
#   kitewake optimize models/dual_kite_paper_ni.yaml --out out/ni
dynamics:
  type: dual_kite
  fictitious_forces: true   # homotopy only: fixed at zero in the final steps

solver:
  type: ipopt
  tol: 1e-8
  max_iter: 1000
  print_level: 5

optimize:
  intervals: 8
  degree: 4
  periodicity: role_reversal
  objective_output: tether_force
  period_min: 1.0
  period_max: 10.0
  phase_fix: dq0.y
  induction: false
