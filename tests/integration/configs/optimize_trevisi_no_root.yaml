# The single kite's optimum is beyond trevisi_steady's closure (no root at lambda 11.9, C_L 1.5):
# the run fails with the reason, and keeps the last solved step's results.
dynamics:
  type: single_kite
  fictitious_forces: true
  min_height: 50        # keep the loop clear of the ground
wake: trevisi_steady
solver:
  type: ipopt
  max_iter: 1000
  print_level: 5
optimize:
  periodicity: periodic
  intervals: 8
  degree: 4
  period_min: 4
  period_max: 60
  phase_fix: dq.z
  induction: true
  induction_steps: [0.1, 0.3, 0.6, 1.0]
  hold_period_for_wake: false
  # The element-wake window is not used by a steady wake, but its rule is
  # checked whatever the wake: with one loop of 8 intervals N_f is at most 3.
  window_neighbours: 2
