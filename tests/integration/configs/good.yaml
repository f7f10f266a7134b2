# A valid scenario: two components with parameters.
convection:
  type: near
  direction: x
solver:
  type: ipopt
  tol: 1.0e-6
  options: {mu_init: 0.01}
