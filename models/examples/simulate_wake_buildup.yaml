# The wake of paper B's dual kite on its circular initial-guess orbit built up from a
# vortex-free start (as DUST in paper B Fig. 6) beside the periodic wake: hybrid (Eq. 28),
# far-wake convection (Eq. 32), 6.5 periods of wake history (Sect. 4.2).
#   kitewake simulate models/examples/simulate_wake_buildup.yaml --out results/wake_buildup
wake:
  type: hybrid
  near_wake_time: 0.5       # T: each wing ignores its own wake younger than this
  own_loop_time: 0.5        # T_A = T: the own wake as dipoles
  other_loop_time: 10.62    # T_B: the other wing's wake as loops for one loop period
convection: far
simulate:
  mode: wake_buildup
  trajectory: dual_kite_circle.csv
  wings: 2
  anchor: moving
  period: 10.62155541
  wind: [11.979113452507281, 0, 0]
  wing_area: 200
  aspect_ratio: 10
  span_efficiency: 0.749
  near_wake_cutoff: 0.5
  periods: 6.5
  samples: 48
  tolerance: 1.0e-4
