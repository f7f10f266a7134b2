# A key of another mode and a wake without its convection law: both reported, by check too.
dynamics: single_kite
wake: vortex_dipole
simulate:
  mode: time_marching
  duration: 1
  samples: 48
