# A single kite released crosswind at 30 deg elevation with fixed controls,
# integrated for 20 s (Radau IIA) with the wake it sheds from a vortex-free
# start (vortex dipoles, far-wake convection): the DAE of paper B Sect. 2
# coupled with the discrete wake of Sect. 3.
#   kitewake simulate models/examples/single_kite_marching.yaml --out results/single_kite_marching
dynamics:
  type: single_kite
  wind_speed: 10
wake:
  type: vortex_dipole
  near_wake_time: 0.5
convection: far
simulate:
  mode: time_marching
  duration: 20
  output_interval: 0.1
  near_wake_cutoff: 0.5
  initial_state: {CL: 0.8}
