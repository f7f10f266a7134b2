"""check_halving.py HALVED_SUMMARY PLAIN_SUMMARY: an optimize run whose
induction step was cut short and retried in halves (optimize.induction_halvings)
against the same problem solved through fixed steps.

Asserts: some attempt stopped at optimize.induction_step_max_iter; every
attempt that did not converge is followed by a solved step at a wake factor
between the last solved one and the attempt's (the half); the solved wake
factors rise to 1; the optimum is the fixed-step run's (another homotopy path
to the same KKT point: the average tether force to 1e-10 relative; we get
1e-14, and another optimum of this problem differs by far more)."""
import json
import sys

halved = json.load(open(sys.argv[1]))
plain = json.load(open(sys.argv[2]))
assert halved["status"] == "solved", halved["status"]
steps = [s for s in halved["steps"] if s["step"].startswith("induction ")]
capped = [s for s in steps if "induction_step_max_iter" in s.get("solver_status", "")]
assert capped, "no induction step was stopped at its iteration cap"
solved = 0.0
for k, s in enumerate(steps):
    factor = float(s["step"].split()[1])
    if s["status"] == "solved":
        assert factor > solved, f"{s['step']}: the wake factor did not rise from {solved}"
        solved = factor
    else:
        nxt = steps[k + 1]
        half = float(nxt["step"].split()[1])
        assert solved < half < factor, f"after {s['step']} ({s['status']}): {nxt['step']} is not between"
assert solved == 1.0, f"the last solved wake factor is {solved}"
a, b = halved["avg_tether_force_N"], plain["avg_tether_force_N"]
print(f"{len(capped)} attempt(s) cut short, {len(steps)} induction steps; force {a} against {b} ({(a - b) / b:.2e})")
sys.exit(0 if abs(a - b) <= 1e-10 * abs(b) else 1)
