# Induction factors of the dual kite's periodic wake (the orbit of
# simulate_dual_kite_circle.yaml) on a plane across the wind through the
# orbit's centre, at t = 0 (paper B Fig. 7 shows the same kind of map).
#   kitewake simulate models/examples/simulate_field_map.yaml --out results/field_map
wake:
  type: hybrid
  near_wake_time: 0.5
  own_loop_time: 0.5
  other_loop_time: 10.62
convection: far
simulate:
  mode: field_map
  trajectory: dual_kite_circle.csv
  wings: 2
  anchor: moving
  period: 10.62155541
  wind: [11.979113452507281, 0, 0]
  near_wake_cutoff: 0.5
  periods: 6.5
  time: 0
  plane_origin: [613.8, -100, 254.4]
  plane_u: [0, 200, 0]
  plane_v: [0, 0, 200]
  resolution_u: 41
  resolution_v: 41
  tolerance: 1.0e-4
