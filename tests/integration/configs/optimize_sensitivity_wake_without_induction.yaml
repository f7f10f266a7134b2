# The wake's core radius named as a sensitivity while the NLP has no wake
# (induction off): refused by `check`, with what the components carry.
dynamics: single_kite
wake: {type: hybrid, core_radius: 2}
convection: far
solver: ipopt
optimize:
  periodicity: periodic
  window_neighbours: 2
  sensitivities: [wake.core_radius]
