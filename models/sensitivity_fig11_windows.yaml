# Paper B Fig. 11 with both windows of influence: each wake parameter lowered
# from the reference (M 24, N_d 3, N_f 4) one at a time, case A (Table 3),
# and the no-induction case, with the discrete window of Eq. 56-57 and with
# the continuous window (optimize.window: continuous); E (Eq. 61) against the
# reference with the discrete window (case 0), beside the CPU time per
# iteration (docs/validation.md, "A window that moves with the wing").
#   kitewake sweep models/sensitivity_fig11_windows.yaml --out results/fig11_windows
base: dual_kite_paper_ref.yaml
mode: paired
include_base: true      # case 0: the reference, discrete window
workers: 1              # one case at a time, so the timings are comparable
warm_start: none        # every case cold, as in sensitivity_fig11.yaml
figure_error: force_and_period
labels: [M 8, M 12, M 16, N_d 0, N_d 1, N_d 2, N_f 0, N_f 1, N_f 2, N_f 3, A, NI,
         cont. ref, cont. M 8, cont. M 12, cont. M 16, cont. N_d 0, cont. N_d 1, cont. N_d 2,
         cont. N_f 0, cont. N_f 1, cont. N_f 2, cont. N_f 3, cont. A]
vary:
  optimize.window:            [discrete, discrete, discrete, discrete, discrete, discrete, discrete, discrete,
                               discrete, discrete, discrete, discrete,
                               continuous, continuous, continuous, continuous, continuous, continuous, continuous,
                               continuous, continuous, continuous, continuous, continuous]
  optimize.wake_elements:     [8, 12, 16, 24, 24, 24, 24, 24, 24, 24, 8, 24,
                               24, 8, 12, 16, 24, 24, 24, 24, 24, 24, 24, 8]
  optimize.duplicates:        [3, 3, 3, 0, 1, 2, 3, 3, 3, 3, 2, 3,
                               3, 3, 3, 3, 0, 1, 2, 3, 3, 3, 3, 2]
  optimize.window_neighbours: [4, 4, 4, 4, 4, 4, 0, 1, 2, 3, 1, 4,
                               4, 4, 4, 4, 4, 4, 4, 0, 1, 2, 3, 1]
  optimize.induction:         [true, true, true, true, true, true, true, true, true, true, true, false,
                               true, true, true, true, true, true, true, true, true, true, true, true]
