# The window 2 N_f + 1 = 17 is wider than the 16 window intervals of a loop.
dynamics: {type: dual_kite, fictitious_forces: true}
wake: {type: hybrid, near_wake_time: 1, own_loop_time: 1, other_loop_time: 2}
convection: far
solver: ipopt
optimize:
  induction: true
  window_neighbours: 8
