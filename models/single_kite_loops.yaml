# The single kite of single_kite_two_loops.yaml at one, two and three loops
# per period, each loop resolved alike (8 intervals, 16 elements, 8 window
# intervals per loop, the own wake ignored for half a loop), each K beside
# the one-loop problem whose wake reaches as far back: K = 2 with N_d = 1 and
# K = 1 with N_d = 3 see four loops back, K = 3 with N_d = 0 and K = 1 with
# N_d = 2 (single_kite_hybrid.yaml) three. docs/validation.md, "Several loops
# per period", tabulates it; each case's summary.json has loop_averages.
#   kitewake sweep models/single_kite_loops.yaml --out results/single_kite_loops
base: single_kite_two_loops.yaml
mode: paired
include_base: true
workers: 1              # one case at a time, so the timings are comparable
warm_start: none        # every case through the homotopy
labels: [K 1 N_d 3, K 1 N_d 2, K 3 N_d 0]
vary:
  optimize.loops_per_period: [1, 1, 3]
  optimize.intervals: [8, 8, 24]
  optimize.wake_elements: [16, 16, 48]
  optimize.window_intervals: [8, 8, 24]
  optimize.duplicates: [3, 2, 0]
  optimize.period_min: [4, 4, 12]
  optimize.period_max: [60, 60, 180]
  wake:
    - "{type: hybrid, near_wake_time: 0.5, own_loop_time: 0.5, core_radius: 1.4}"
    - "{type: hybrid, near_wake_time: 0.5, own_loop_time: 0.5, core_radius: 1.4}"
    - "{type: hybrid, near_wake_time: 0.16666666666666666, own_loop_time: 0.16666666666666666, core_radius: 1.4}"
