# A pumping power curve of the Ampyx AP2 reference system
# (single_kite_pumping.yaml): the average reel-out power over the optimal
# cycle against the wind speed at 100 m, without induction and with the
# long-period wake.
#   kitewake sweep models/pumping_power_curve.yaml --out results/pumping_power_curve
base: single_kite_pumping.yaml
mode: cartesian
vary:
  dynamics.wind_speed: [14, 12, 10, 8, 6]
  optimize.induction: [false, true]
