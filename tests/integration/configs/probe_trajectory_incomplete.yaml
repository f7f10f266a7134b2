# Mode (b) of probe without its keys and components: `check` reports all five.
probe:
  trajectory: ../../../models/examples/circle_trajectory.csv
  span: 44.72
