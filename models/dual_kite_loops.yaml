# Paper B's dual kite at one, two and three loops per period with cores that
# grow with age (dual_kite_two_loops.yaml, the base: K = 2), each loop
# resolved as case A resolves its loop (16 intervals, 16 elements per wing,
# 16 window intervals, the window 3 of them per loop), beside the one-loop
# problems: K = 1 with plain periodicity and the same reach of the wake (two
# loops back: N_d = 1), case A itself (role reversal, 1.5 loops back) and
# K = 3 with role reversal (1.5 loops back: N_d = 0); every case with the
# base's bound of 5 m/s on each induced component. docs/validation.md,
# "Several loops per period", tabulates it with each orbit's momentum balance.
#   kitewake sweep models/dual_kite_loops.yaml --out results/dual_kite_loops
#   python3 docs/examples/loop_momentum.py results/dual_kite_loops/cases/*/out
base: dual_kite_two_loops.yaml
mode: paired
include_base: true
workers: 1              # one case at a time, so the timings are comparable
warm_start: none        # every case through the homotopy
labels: [K 1 periodic N_d 1, K 1 role reversal (case A), K 3 role reversal]
vary:
  optimize.loops_per_period: [1, 1, 3]
  optimize.periodicity: [periodic, role_reversal, role_reversal]
  optimize.intervals: [16, 8, 24]
  optimize.wake_elements: [16, 8, 24]
  optimize.window_intervals: [16, 8, 24]
  optimize.duplicates: [1, 2, 0]
  optimize.period_min: [2, 1, 3]
  optimize.period_max: [20, 10, 30]
  wake:
    - "{type: hybrid, near_wake_time: 0.5, own_loop_time: 0.5, other_loop_time: 1, core_radius: 4.5, core_growth_viscosity: 4}"
    - "{type: hybrid, near_wake_time: 1, own_loop_time: 1, other_loop_time: 2, core_radius: 4.5, core_growth_viscosity: 4}"
    - "{type: hybrid, near_wake_time: 0.3333333333333333, own_loop_time: 0.3333333333333333, other_loop_time: 0.6666666666666666, core_radius: 4.5, core_growth_viscosity: 4}"
