dynamics: single_kite
wake: gaunaa
convection: far
solver: ipopt
optimize:
  periodicity: periodic
  window_neighbours: 2
  induction: true
