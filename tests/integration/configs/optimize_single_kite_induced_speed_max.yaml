# The single kite of models/single_kite_hybrid.yaml with its induced velocity
# bounded (optimize.induced_speed_max): every component at every node within
# the bound, and the bound active (cli.optimize_induced_speed_max_bounds_the_wake).
dynamics:
  type: single_kite
  fictitious_forces: true
  min_height: 50        # keep the loop clear of the ground
wake:
  type: hybrid
  near_wake_time: 0.5
  own_loop_time: 0.5
  core_radius: 1.4      # 0.1 b
convection: far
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
  induced_speed_max: 0.2   # m/s; the unguarded optimum's largest component is 0.37 m/s
  wake_elements: 16
  duplicates: 2
  window_intervals: 8
  window_neighbours: 2
  induction_steps: [0.1, 0.3, 0.6, 1.0]
  # With one wing the power step converges with T free (it falls to its lower
  # bound) and the weak own wake is added there; holding T at the guess's
  # 16 s, as the dual kite needs, did not converge in the power step.
  hold_period_for_wake: false
