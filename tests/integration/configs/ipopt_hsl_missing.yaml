# An HSL solver asked for on a machine without HSL's library: refused when
# the plugin is built (by `kitewake check` too), with where to get it.
solver:
  type: ipopt
  linear_solver: ma57
