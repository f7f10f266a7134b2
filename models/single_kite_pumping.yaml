# A pumping cycle of a rigid-wing kite: the Ampyx AP2 reference system
# (E. C. Malz, J. Koenemann, S. Sieberling, S. Gros, "A reference model for
# airborne wind energy systems for optimization and control", Renewable
# Energy 140, 2019; the limits of G. Licitra et al., "Performance assessment
# of a rigid wing airborne wind energy pumping system", Energy 173, 2019, as
# AWEbox's ampyx_ap2_settings.py sets them), as a point mass: the average
# reel-out power F l' over a periodic cycle of reel-out windings and a
# reel-in, the cycle found by the optimizer (one periodic OCP, the reeling
# direction free within its bounds).
#   kitewake optimize models/single_kite_pumping.yaml --out results/pumping
#
# The wing: S = 3 m^2, b = 5.5 m (AR = 10.08), m = 36.8 kg. Its polar (Licitra
# 2014, in AWEbox's ampyx_data.py: C_L = 0.5284 + 4.6306 alpha, C_D = 0.0273 +
# 0.0965 alpha + 1.2697 alpha^2, alpha in [-6, 9] deg) as C_D0 + C_L^2/(pi AR e),
# fitted over alpha in [0, 9] deg (C_L 0.53 to 1.26): C_D0 = 0.0150, e = 0.875
# (within 8 % of the polar; its largest C_L/C_D 21.5 and C_L^3/C_D^2 386
# against 21.5 and 395).
dynamics:
  type: single_kite
  reeling: true
  fictitious_forces: true
  wing_area: 3.0
  aspect_ratio: 10.08
  span_efficiency: 0.875
  cd0: 0.0150
  wing_mass: 36.8
  lift_coefficient_max: 1.25       # alpha = 9 deg
  # The tether: 2 mm, 4.6 g/m, C_D 1.2, its drag on 5 elements.
  tether_diameter: 0.002
  tether_density: 1464.2           # 0.0046 kg/m / (pi (0.002 m)^2 / 4)
  tether_drag_coefficient: 1.2
  tether_drag_elements: 5
  # Wind: power law, 10 m/s at 100 m, exponent 0.15.
  wind_profile: power
  wind_speed: 10
  wind_reference_height: 100
  wind_exponent: 0.15
  # Limits.
  min_height: 100
  tether_length_min: 10
  tether_length_max: 700
  reel_speed_min: -15
  reel_speed_max: 20
  reel_acceleration_max: 2.4
  tether_force_min: 50
  tether_force_max: 1800
  airspeed_min: 10
  airspeed_max: 32
  # The guess: windings on a 15 deg cone at 45 deg elevation, the tether
  # reeled out from 200 m by 150 m and back in.
  guess_tether_length: 200
  guess_elevation: 0.7854
  guess_cone: 0.2618
  guess_speed: 20
  guess_lift_coefficient: 0.8
  guess_windings: 3
  guess_reel_stroke: 150
  guess_reel_out_fraction: 0.75
# The wake for a long period, as paper B suggests (Sect. 7): the wing ignores
# its own near wake (younger than a tenth of the period, about 7 s: the
# induced drag of the polar), sees the rest as dipoles, and one duplicate
# of each element stands for the cycles before (the previous cycle's wake
# is 500-700 m downwind). models/single_kite_pumping_hybrid.yaml holds the
# hybrid wake it is measured against.
wake:
  type: vortex_dipole
  near_wake_time: 0.1
  core_radius: 0.55      # 0.1 b
convection: far
solver:
  type: ipopt
  max_iter: 1500
  print_level: 5
optimize:
  periodicity: periodic
  objective_output: reel_out_power
  intervals: 60
  degree: 4
  period_min: 20
  period_max: 70
  path_constraints_at: collocation_nodes   # the limits hold all along the cycle
  phase_fix: dl
  # With the wake; `induction: false` is the no-induction (NI) cycle
  # (models/pumping_power_curve.yaml runs both over the wind speeds).
  induction: true
  wake_elements: 60
  duplicates: 1
  window_intervals: 12
  window_neighbours: 5
  induction_steps: [0.3, 0.6, 1.0]
  # The period sits at its upper bound with and without the wake: the
  # homotopy frees it from the start (no separate last step).
  hold_period_for_wake: false
