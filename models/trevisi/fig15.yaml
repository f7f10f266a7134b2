# Paper T Fig. 15: glide ratio against C_L for AR = 20, kappa_0 = 0.15,
# C_D0 = 0.05, with the two QBlade wing speed ratios quoted in Sect. 5.2
# (C_L = 0.55: lambda = 10.1; C_L = 1.3: lambda = 15.1) as reference points.
#   kitewake steady models/trevisi/fig15.yaml --out results/trevisi_fig15
steady:
  aspect_ratio: 20
  inverse_turning_ratio: 0.15
  parasitic_drag: 0.05
  lift_coefficient_range: [0.2, 1.6, 29]
  reference: [0.55, 10.1, 1.3, 15.1]
  title: "Paper T Fig. 15: AR = 20, kappa_0 = 0.15, C_D0 = 0.05"
