solver:
  type: ipopt
  tl: 1.0e-6
convection: {type: nera}
wake_model: {type: smoothed_dipole}
