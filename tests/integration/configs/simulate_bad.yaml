wake: vortex_loop
simulate:
  trajectory: nowhere.csv
  wind: [10, 0, 0]
