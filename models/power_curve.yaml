# Beyond the paper: a power curve of the dual kite, the average tether force
# against the wind speed, without induction and with the hybrid wake (case A
# discretization, which is within 5 % of the reference at a third of its cost).
#   kitewake sweep models/power_curve.yaml --out results/power_curve
base: dual_kite_paper_a.yaml
mode: cartesian
vary:
  dynamics.wind_speed: {from: 8, to: 14, step: 2}
  optimize.induction: [false, true]
