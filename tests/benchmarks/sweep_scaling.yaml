# Six cases of paper B's NI problem (wind 10.5-13 m/s), each from the
# homotopy: the sweep's scaling over local workers and MPI ranks
# (tests/benchmarks/sweep_scaling.sh; docs/performance.md).
base: ../../models/dual_kite_paper_ni.yaml
mode: cartesian
warm_start: none
vary:
  dynamics.wind_speed: {from: 10.5, to: 13, step: 0.5}
