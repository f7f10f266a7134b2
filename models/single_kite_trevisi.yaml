# The single kite of single_kite_hybrid.yaml with a steady wake of paper T
# instead of the element wake: the far wake's induction at the wing from the
# loop's operating point (kappa_0 = (b/2)/R_0 from the loop's mean radius, the
# mean C_L, the wing speed ratio lambda = u_0 / v_r; kernels/steady_orbit.hpp),
# differentiable in the orbit, so the optimizer trades the loop's radius
# against induction (paper T: "tight trajectories increase induced
# velocities"). Only the far wake is added: the kite's polar already has the
# near wake's induced drag. No convection law: the model transports its wake.
#
# The model is Gaunaa et al.'s far wake with paper T's near wake (paper T
# Eq. 53). trevisi_steady's closure (Eq. 45 or 51) has no root at this
# kite's optimum: C_L = 1.5 at lambda = 11-12 puts the near-wake downwash
# alone at lambda C_L / (pi AR) = 0.57, and the far wake drives a_z to 1 (the
# wake comes to rest, outside paper T's assumptions); `optimize` stops there
# with the closure's error. Lighter loading (lambda C_L / (pi AR) below about
# 0.3, as in paper T's cases) is where trevisi_steady applies.
#   kitewake optimize models/single_kite_trevisi.yaml --out results/single_kite_trevisi
dynamics:
  type: single_kite
  fictitious_forces: true
  min_height: 50        # keep the loop clear of the ground
wake: gaunaa
solver:
  type: ipopt
  max_iter: 1000
  print_level: 5
optimize:
  periodicity: periodic
  intervals: 8
  degree: 4
  period_min: 4
  period_max: 60
  phase_fix: dq.z
  induction: true
  induction_steps: [0.1, 0.3, 0.6, 1.0]
  hold_period_for_wake: false
  # The element-wake window is not used by a steady wake, but its rule is
  # checked whatever the wake: with one loop of 8 intervals N_f is at most 3.
  window_neighbours: 2
