# Paper B's hybrid reference with each modelling choice of the paper's own
# code (dual_kite_paper_code.yaml) switched on alone, then all together, each
# from the circular guess through the shipped homotopy. docs/validation.md
# puts each case against Table 4.
#   kitewake sweep models/paper_code_switches.yaml --out results/paper_code_switches
base: dual_kite_paper_ref.yaml
mode: paired
include_base: true
warm_start: none
labels: [separation 0.8 b, no core, convection along the wind, N_d + 1 copies, bounds at interval ends, all]
vary:
  wake.separation_factor: [0.8, 0.7853981633974483, 0.7853981633974483, 0.7853981633974483, 0.7853981633974483, 0.8]
  wake.core_radius: [4.5, 0, 4.5, 4.5, 4.5, 0]
  convection.induced: [full, full, along_wind, full, full, along_wind]
  optimize.duplicates_after_near_wake: [false, false, false, true, false, true]
  optimize.bounds_at: [collocation_nodes, collocation_nodes, collocation_nodes, collocation_nodes, interval_ends, interval_ends]
