# models/single_kite_hybrid.yaml with its wake added in one induction step
# of at most 2 iterations while halvings are left: the step is cut short and
# retried in halves (optimize.induction_halvings) until the wake factor
# reaches 1. cli.optimize_halves_an_induction_step compares the optimum
# with the shipped file's (four fixed steps).
dynamics:
  type: single_kite
  fictitious_forces: true
  min_height: 50
wake:
  type: hybrid
  near_wake_time: 0.5
  own_loop_time: 0.5
  core_radius: 1.4
convection: far
solver:
  type: ipopt
  max_iter: 1000
  print_level: 0
optimize:
  periodicity: periodic
  intervals: 8
  degree: 4
  period_min: 4
  period_max: 60
  phase_fix: dq.z
  induction: true
  wake_elements: 16
  duplicates: 2
  window_intervals: 8
  window_neighbours: 2
  induction_steps: [1.0]
  induction_step_max_iter: 2
  induction_halvings: 2
  hold_period_for_wake: false
