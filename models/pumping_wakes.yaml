# The pumping cycle of single_kite_pumping.yaml (Ampyx AP2 reference system,
# 10 m/s) with the long-period wake it ships with (dipoles past the near wake,
# one duplicate), measured against paper B's hybrid wake (loops up to 0.4 T,
# two duplicates) and against no induction: E (paper B Eq. 61) against the
# base, and each case's CPU time.
#   kitewake sweep models/pumping_wakes.yaml --out results/pumping_wakes
base: single_kite_pumping.yaml
mode: paired
include_base: true
workers: 1              # one case at a time, so the timings are comparable
warm_start: none        # every case through the homotopy
labels: [hybrid, no induction]
vary:
  wake:
    - "{type: hybrid, near_wake_time: 0.1, own_loop_time: 0.4, core_radius: 0.55}"
    - "{type: vortex_dipole, near_wake_time: 0.1, core_radius: 0.55}"
  optimize.duplicates: [2, 1]
  optimize.induction: [true, false]
