# The induced velocity of the periodic wake of a wing on a circular orbit
# (paper B Sect. 4: analytic wake of Eq. 18-19, far-wake convection Eq. 32,
# hybrid loops and dipoles Eq. 28).
#   kitewake probe models/examples/probe_circle.yaml \
#       --points models/examples/probe_points.csv --out induced.csv
wake:
  type: hybrid
  other_loop_time: 10.47   # one period of loops, dipoles beyond
convection: far
probe:
  trajectory: circle_trajectory.csv
  period: 10.471975512     # 2 pi 50 m / 30 m/s
  span: 44.72
  aspect_ratio: 10
  span_efficiency: 0.749
  wind: [12, 0, 0]
  tether_anchor: [-400, 0, 0]
  time: 0
  near_wake_cutoff: 0.5    # T of Eq. 19: the wing ignores its own younger wake
  history: 68.07           # 6.5 periods, as in paper B Sect. 4.2
  tolerance: 1.0e-5
