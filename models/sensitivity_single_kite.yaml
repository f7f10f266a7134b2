# Paper B Fig. 11 for the single kite, with the other wake kinds as points of
# the same trade-off: E (Eq. 61) against the hybrid reference
# (single_kite_hybrid.yaml: M 16, N_d 2, N_f 2) beside the CPU time per
# iteration, for coarser and finer element wakes, no induction, and paper T's
# steady wake at the loop's operating point (Gaunaa's far wake; no
# convection law beside it).
#   kitewake sweep models/sensitivity_single_kite.yaml --out results/single_kite_tradeoff
base: single_kite_hybrid.yaml
mode: paired
include_base: true
workers: 1              # one case at a time, so the timings are comparable
warm_start: none        # every case through the homotopy (see sensitivity_fig11.yaml)
labels: [N_d 0, N_d 1, N_d 8, M 8, N_f 1, no induction, steady (Gaunaa)]
vary:
  optimize.duplicates:        [0, 1, 8, 2, 2, 2, 2]
  optimize.wake_elements:     [16, 16, 16, 8, 16, 16, 16]
  optimize.window_neighbours: [2, 2, 2, 2, 1, 2, 2]
  optimize.induction:         [true, true, true, true, true, false, true]
  wake:
    - "{type: hybrid, near_wake_time: 0.5, own_loop_time: 0.5, core_radius: 1.4}"
    - "{type: hybrid, near_wake_time: 0.5, own_loop_time: 0.5, core_radius: 1.4}"
    - "{type: hybrid, near_wake_time: 0.5, own_loop_time: 0.5, core_radius: 1.4}"
    - "{type: hybrid, near_wake_time: 0.5, own_loop_time: 0.5, core_radius: 1.4}"
    - "{type: hybrid, near_wake_time: 0.5, own_loop_time: 0.5, core_radius: 1.4}"
    - "{type: hybrid, near_wake_time: 0.5, own_loop_time: 0.5, core_radius: 1.4}"
    - gaunaa
  convection:                 [far, far, far, far, far, far, ~]
