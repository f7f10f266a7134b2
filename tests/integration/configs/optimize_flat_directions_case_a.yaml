# Paper B case A (models/dual_kite_paper_a.yaml) with what its optimum determines
# (optimize.flat_directions: the curvature of the optimal force in T and the design).
dynamics:
  type: dual_kite
  fictitious_forces: true   # homotopy only: fixed at zero in the final steps

# Inside `optimize`, element ages are in units of the half period T, so these
# times are the paper's hybrid (Sect. 5.2): the own wake is ignored for one
# half period (the near wake, Eq. 19) and dipoles beyond (T_A = T); the other
# wing's wake is loops for one full rotation (T_B = 2T), dipoles beyond.
wake:
  type: hybrid
  near_wake_time: 1
  own_loop_time: 1
  other_loop_time: 2
  # The paper's kernels are singular; in the optimizer a wing can then be led
  # onto a filament of the other wing's wake, where the induced velocity is
  # unbounded (we saw 527 m/s). A core of about a tenth of the span removes that.
  core_radius: 4.5

convection:
  type: far   # paper B Eq. 32: u_inf + the far-wake induced velocity at the wing

solver:
  type: ipopt
  tol: 1e-8
  max_iter: 1000
  print_level: 5

optimize:
  flat_directions: true
  intervals: 8
  degree: 4
  periodicity: role_reversal
  objective_output: tether_force
  period_min: 1.0
  period_max: 10.0
  phase_fix: dq0.y
  induction: true
  wake_elements: 8
  duplicates: 2
  window_intervals: 8
  window_neighbours: 1
  induction_steps: [0.1, 0.3, 0.6, 1.0]   # the wake factor, raised at the guess period, which is then freed
