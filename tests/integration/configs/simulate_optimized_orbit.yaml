# The hybrid wake along the NI optimum of paper B (written by
# cli.optimize_ni_reproduces_table4 as orbit.csv; the loop is 2 T = 2 s).
# Free convection and a core: at T = 1 s the NI orbit flies through the wake of
# the other wing, where the far-wake fixed point does not settle.
wake: {type: hybrid, near_wake_time: 1.0, own_loop_time: 1.0, other_loop_time: 2.0, core_radius: 4.5}
convection: free
simulate:
  mode: periodic_orbit
  trajectory: ../../../optimize_ni/orbit.csv
  wings: 2
  anchor: moving
  period: 2.0
  wind: [11.979113452507281, 0, 0]
  near_wake_cutoff: 1.0
  periods: 4
  samples: 24
  tolerance: 1.0e-3
