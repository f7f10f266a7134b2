# Paper T Fig. B6: glide ratio against C_L for AR = 10, kappa_0 = 0.2, C_D0 = 0.05
# (App. B; the paper gives its QBlade results only as plotted squares).
#   kitewake steady models/trevisi/b6.yaml --out results/trevisi_b6
steady:
  aspect_ratio: 10
  inverse_turning_ratio: 0.2
  parasitic_drag: 0.05
  lift_coefficient_range: [0.2, 1.6, 29]
  title: "Paper T Fig. B6: AR = 10, kappa_0 = 0.2, C_D0 = 0.05"
