# An element wake where `steady` needs a steady wake model.
wake: hybrid
steady:
  aspect_ratio: 20
  inverse_turning_ratio: 0.15
  parasitic_drag: 0.05
  lift_coefficients: [1.0]
