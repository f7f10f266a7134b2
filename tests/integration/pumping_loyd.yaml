# The pumping cycle of models/single_kite_pumping.yaml's wing (Ampyx AP2
# polar) with gravity, tether mass and tether drag switched off, no force or
# airspeed limit and a 4 mm tether: the setting of Loyd's crosswind limit,
# which tests/integration/check_pumping_loyd.py holds the optimum against
# (an energy identity, Loyd's limit for a free kite, and the limit corrected
# by the optimized orbit's own cosine losses).
dynamics:
  type: single_kite
  reeling: true
  fictitious_forces: true
  wing_area: 3.0
  aspect_ratio: 10.08
  span_efficiency: 0.875
  cd0: 0.0150
  wing_mass: 36.8
  lift_coefficient_max: 1.25
  tether_diameter: 0.004
  gravity: 0
  tether_density: 0
  tether_drag_coefficient: 0
  wind_speed: 6
  # Without gravity the problem is symmetric about the wind axis; the
  # lowest altitude breaks the symmetry (the orbit rides on it).
  min_height: 60
  tether_length_max: 700
  reel_speed_min: -15
  reel_speed_max: 20
  reel_acceleration_max: 2.4
  guess_tether_length: 300
  guess_elevation: 0.45
  guess_cone: 0.17
  guess_speed: 50
  guess_windings: 3
  guess_reel_stroke: 30
  guess_reel_out_fraction: 0.85
solver:
  type: ipopt
  max_iter: 1500
  print_level: 0
optimize:
  periodicity: periodic
  objective_output: reel_out_power
  intervals: 48
  degree: 4
  period_min: 8
  period_max: 40
  phase_fix: dl
  induction: false
  path_constraints_at: collocation_nodes
