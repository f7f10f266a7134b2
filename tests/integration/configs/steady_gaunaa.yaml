# kitewake steady with the scenario's own steady wake model: paper T Fig. 15's
# wing (AR 20, kappa_0 0.15, C_D0 0.05) with Gaunaa's far wake.
wake: gaunaa
steady:
  aspect_ratio: 20
  inverse_turning_ratio: 0.15
  parasitic_drag: 0.05
  lift_coefficient_range: [0.2, 1.6, 29]
  reference: [0.55, 10.1, 1.3, 15.1]
