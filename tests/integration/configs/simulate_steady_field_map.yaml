# A field map needs the wake's elements; a steady model has none.
wake: gaunaa
simulate:
  mode: field_map
  trajectory: ../../../models/examples/dual_kite_circle.csv
  wings: 2
  anchor: moving
  period: 10.62155541
  wind: [12, 0, 0]
  near_wake_cutoff: 0.5
