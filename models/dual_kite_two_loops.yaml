# Paper B's dual kite flying two loops per period (Sect. 7's multi-loop
# orbit), each loop resolved as case A resolves its loop (16 intervals, 16
# elements per wing, 16 window intervals, the window 3 of them per loop), with
# plain periodicity (an even number of loops cannot reverse the roles). The
# wake reaches one period (two loops) back (N_d = 0).
#
# The filaments' cores grow with age (Lamb-Oseen's law with an eddy
# viscosity, wake.core_growth_viscosity). Unbounded, the two loops move into
# each other's wake and feed each other's strength without end, with fixed or
# growing cores; so each induced component is bounded at 5 m/s, and the
# optimum sits on that bound, with a thrust no momentum balance of its loop
# allows: it says where this wake model stops holding, not how a dual kite
# flies two loops (docs/validation.md, "Several loops per period").
#   kitewake optimize models/dual_kite_two_loops.yaml --out results/dual_kite_two_loops
#   python3 docs/examples/loop_momentum.py results/dual_kite_two_loops
dynamics:
  type: dual_kite
  fictitious_forces: true

# Ages in periods T (two loops): the own wake is ignored for half a loop
# (0.25 T, case A's near wake), dipoles beyond; the other wing's wake is
# loops for one loop (0.5 T), dipoles beyond.
wake:
  type: hybrid
  near_wake_time: 0.25
  own_loop_time: 0.25
  other_loop_time: 0.5
  core_radius: 4.5
  core_growth_viscosity: 4   # m^2/s: a core of 4.5 m is 11 m one loop (5 s) later

convection: far

solver:
  type: ipopt
  tol: 1e-8
  max_iter: 1000
  print_level: 5

optimize:
  intervals: 32
  degree: 4
  periodicity: periodic
  loops_per_period: 2
  objective_output: tether_force
  period_min: 4.0     # 2 s per loop, case A's bound
  period_max: 40.0
  phase_fix: dq0.y
  induction: true
  induced_speed_max: 5
  wake_elements: 32
  duplicates: 0
  window_intervals: 32
  window_neighbours: 1
  induction_steps: [0.1, 0.3, 0.6, 1.0]
