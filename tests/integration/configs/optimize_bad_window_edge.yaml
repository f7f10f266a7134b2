# The continuous window's edge of 9 element spacings (3 window intervals at
# M = 24, N_w = 8) does not fit beside 2 N_f + 1 = 15 in the 16 of a loop.
dynamics: {type: dual_kite, fictitious_forces: true}
wake: {type: hybrid, near_wake_time: 1, own_loop_time: 1, other_loop_time: 2}
convection: far
solver: ipopt
optimize:
  induction: true
  window_neighbours: 7
  window: continuous
  window_edge: 9
