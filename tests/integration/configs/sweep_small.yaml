# A small cartesian sweep of the NI problem (N 2-3, d 2): four cases of a few
# seconds, for the sweep runner's tests (serial, parallel, resumed, MPI).
base: optimize_small_ipopt.yaml
mode: cartesian
vary:
  dynamics.wind_speed: [10, 12]
  optimize.intervals: {from: 2, to: 3, step: 1}
