dynamics: {type: single_kite, wind_speed: 0}
simulate:
  mode: time_marching
  duration: 1
  initial_state: {dq.y: 0}
