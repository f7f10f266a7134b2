dynamics: single_kite
simulate:
  mode: time_marching
  duration: 1
  initial_state: {q.x: 500}
