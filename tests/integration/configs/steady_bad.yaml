steady:
  aspect_ratio: 20
  inverse_turning_ratio: 1.2
  lift_coefficients: [0.5, 0, 1.0]
  parasitic_drag: 0.05
