# The single kite of single_kite_hybrid.yaml flying two loops per period
# (paper B Sect. 7's multi-loop orbit): each loop may differ from the other
# and adapt to the wake the other one left. Each loop is resolved as the one
# loop of single_kite_hybrid.yaml is (8 intervals, 16 elements, 8 window
# intervals per loop), so the counts over the period are twice theirs. Ages
# count periods T (two loops): the kite ignores its own wake for half a loop
# (0.25 T), then sees it as dipoles, for two periods (N_d = 1: four loops).
#   kitewake optimize models/single_kite_two_loops.yaml --out results/single_kite_two_loops
dynamics:
  type: single_kite
  fictitious_forces: true
  min_height: 50        # keep the loops clear of the ground
wake:
  type: hybrid
  near_wake_time: 0.25
  own_loop_time: 0.25
  core_radius: 1.4      # 0.1 b
convection: far
solver:
  type: ipopt
  max_iter: 1000
  print_level: 5
optimize:
  periodicity: periodic
  loops_per_period: 2
  intervals: 16
  degree: 4
  period_min: 8         # 4 s per loop, as single_kite_hybrid.yaml
  period_max: 120
  phase_fix: dq.z
  induction: true
  wake_elements: 32
  duplicates: 1
  window_intervals: 16
  window_neighbours: 2
  # The wake at once: the same optimum (to 1e-9) in 14 wake iterations
  # against 56 through 0.1, 0.3, 0.6, 1 (the first step, where the identical
  # loops of the NI optimum start to differ, took 45).
  induction_steps: [1.0]
  hold_period_for_wake: false
