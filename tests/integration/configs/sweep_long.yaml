# Two cases of the hybrid reference (about a minute each): long enough that a
# case is still running when the sweep_killed test kills its sweep.
base: ../../../models/dual_kite_paper_ref.yaml
mode: cartesian
vary:
  dynamics.wind_speed: [11.5, 12.5]
