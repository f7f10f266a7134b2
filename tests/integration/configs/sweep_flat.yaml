# Two cases of the single kite without a wake (the sensitivities' problem)
# with optimize.flat_directions: results.csv carries each quantity's flatness
# (cli.sweep_carries_the_flat_directions).
base: optimize_sensitivities_single_kite.yaml
mode: cartesian
warm_start: none
vary:
  dynamics.wind_speed: [10, 12]
  optimize.flat_directions: [true]
