# Paper T Fig. B3: glide ratio against C_L for AR = 20, kappa_0 = 0.2, C_D0 = 0.1
# (App. B; the paper gives its QBlade results only as plotted squares).
#   kitewake steady models/trevisi/b3.yaml --out results/trevisi_b3
steady:
  aspect_ratio: 20
  inverse_turning_ratio: 0.2
  parasitic_drag: 0.1
  lift_coefficient_range: [0.2, 1.6, 29]
  title: "Paper T Fig. B3: AR = 20, kappa_0 = 0.2, C_D0 = 0.1"
