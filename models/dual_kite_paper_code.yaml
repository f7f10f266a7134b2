# Paper B's dual-kite reference (dual_kite_paper_ref.yaml: M = 24, N_d = 3,
# N_w = 8, 2 N_f + 1 = 9) with every modelling choice at the one of the
# paper's own code (reference facts Sect. 5 and 7) where ours differs:
#   filament separation 0.8 b        (ours: pi/4 b)
#   no filament core                 (ours: 4.5 m)
#   convection along the wind only   (ours: Eq. 32 in 3-D)
#   N_d + 1 copies of every element  (ours: the own near wake takes one)
#   bounds at the interval ends      (ours: at every collocation node)
# docs/validation.md has each switch alone and together against Table 4
# (models/paper_code_switches.yaml).
#   kitewake optimize models/dual_kite_paper_code.yaml --out out/paper_code
dynamics:
  type: dual_kite
  fictitious_forces: true   # homotopy only: fixed at zero in the final steps

# Element ages in units of the half period T: the paper's hybrid (Sect. 5.2).
wake:
  type: hybrid
  near_wake_time: 1
  own_loop_time: 1
  other_loop_time: 2
  separation_factor: 0.8
  core_radius: 0

convection:
  type: far
  induced: along_wind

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
  induction: true
  wake_elements: 24
  duplicates: 3
  duplicates_after_near_wake: true
  bounds_at: interval_ends
  window_intervals: 8
  window_neighbours: 4
  induction_steps: [0.1, 0.3, 0.6, 1.0]
