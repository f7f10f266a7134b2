# Beyond the paper: a power curve of the dual kite, the average tether force
# against the wind speed, without induction and with the hybrid wake (case A
# discretization, which is within 5 % of the reference at a third of its cost).
#   kitewake sweep models/power_curve.yaml --out results/power_curve
# Each case starts from the solution at the next stronger wind (the sweep's
# warm start runs along the first key): the homotopy from the circular guess
# is most reliable in strong wind, and at 8 m/s it does not converge.
base: dual_kite_paper_a.yaml
mode: cartesian
vary:
  dynamics.wind_speed: [14, 12, 10, 8]
  optimize.induction: [false, true]
