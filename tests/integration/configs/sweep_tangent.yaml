# The single kite without induction over the wind speed, each case from its
# neighbour plus the first-order step along the wind (warm_start: tangent).
base: optimize_sensitivities_single_kite.yaml
mode: cartesian
workers: 1
warm_start: tangent
vary:
  dynamics.wind_speed: [9, 10, 11]
