# Two cases of paper B's NI problem (10-20 s each on one thread), long
# enough that the MPI test can kill a case's process, or a worker rank,
# while it runs.
base: ../../../models/dual_kite_paper_ni.yaml
mode: cartesian
warm_start: none
rank_timeout: 20   # well above a heartbeat (2 s) on a loaded machine
vary:
  dynamics.wind_speed: [11, 13]
