# One at a time from the base (the dual kite's default wind, 11.98 m/s, which
# the file does not spell out) down to 10 and 9 m/s, small NI problem: the
# warm start chains 11.98 -> 10 -> 9 (each case starts from its neighbour
# towards the base), for cli.sweep_warm_start_chain.
base: optimize_small_ipopt.yaml
mode: one_at_a_time
include_base: true
vary:
  dynamics.wind_speed: [10, 9]
