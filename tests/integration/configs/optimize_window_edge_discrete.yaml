# A blended edge belongs to the continuous window only.
dynamics: {type: dual_kite, fictitious_forces: true}
wake: {type: hybrid, near_wake_time: 1, own_loop_time: 1, other_loop_time: 2}
convection: far
solver: ipopt
optimize:
  induction: true
  window_neighbours: 1
  window_edge: 2
