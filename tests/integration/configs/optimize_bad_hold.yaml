# optimize.hold names a quantity the model does not have.
dynamics: {type: dual_kite, fictitious_forces: true}
solver: ipopt
optimize:
  hold: {T: 2.0, l_x: 300}
