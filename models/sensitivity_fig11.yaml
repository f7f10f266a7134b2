# Paper B Sect. 6.2 / Fig. 11: the wake discretization of the reference case
# coarsened one parameter at a time (M, N_d, N_f), and the no-induction case;
# E (Eq. 61) against our reference beside the CPU time per iteration.
#   kitewake sweep models/sensitivity_fig11.yaml --out results/fig11
base: dual_kite_paper_ref.yaml
mode: one_at_a_time
include_base: true      # case 0: the reference (M 24, N_d 3, N_f 4)
workers: 1              # one case at a time, so the timings are comparable
# Every case through the whole homotopy: a warm-started solve takes 5-25
# iterations, over which the solver's set-up (MUMPS's analysis) no longer
# averages out, so its CPU time per iteration would not compare with the
# others'. (Warm started, the N_d and N_f cases take 4-15 s instead of 1-2 min
# and land on the same optima.)
warm_start: none
# E as paper B's figures read it: Eq. 61 over the force and T (the reading that
# gives its 145 % for NI from Table 4; results.csv has Eq. 61 with theta too).
figure_error: force_and_period
vary:
  optimize.wake_elements: [8, 16]
  optimize.duplicates: [0, 1, 2]
  optimize.window_neighbours: [0, 1, 2, 3]
  optimize.induction: [false]
