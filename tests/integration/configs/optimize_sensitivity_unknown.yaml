dynamics: single_kite
solver: ipopt
optimize:
  periodicity: periodic
  window_neighbours: 2
  sensitivities: [dynamics.wind_sped]
