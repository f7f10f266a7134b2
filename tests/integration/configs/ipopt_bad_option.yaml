solver:
  type: ipopt
  options: {mu_inti: 0.01}
