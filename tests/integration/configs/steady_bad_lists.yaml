# Both C_L lists, a range that is not [first, last, count] and an odd reference list.
steady:
  aspect_ratio: 20
  inverse_turning_ratio: 0.15
  parasitic_drag: 0.05
  lift_coefficients: [0.5, 1.0]
  lift_coefficient_range: [1.0, 0.5, 3]
  reference: [0.5, 10, 1.0]
