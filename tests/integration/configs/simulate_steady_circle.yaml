# One wing on a circle of radius 100 m across a 12 m/s wind (axis along x,
# 300 m downwind of the anchor), period 10 s, C_L = 1, with a steady wake:
# the operating point and induction have a closed form (check_simulate.py steady).
wake: gaunaa
simulate:
  mode: periodic_orbit
  trajectory: circle_one_wing.csv
  wings: 1
  period: 10
  wind: [12, 0, 0]
  wing_area: 200
  aspect_ratio: 10
  near_wake_cutoff: 0.5
  samples: 64
