# Two loops per period with role reversal: after half of two loops each wing
# is back where it started, not where the other one was.
dynamics: {type: dual_kite, fictitious_forces: true}
solver: ipopt
optimize:
  intervals: 16
  loops_per_period: 2
  periodicity: role_reversal
