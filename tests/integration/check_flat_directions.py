#!/usr/bin/env python3
"""What the optimum determines (optimize.flat_directions) against re-solved
optima: the scenario solved with flat_directions: true, then re-solved from
its solution with the period held at T* (1 + s) for each relative step s
(period_min = period_max; warm start, tight tolerance); the change of the
average objective output against flat_directions.json's second-order
estimate for T, 1/2 C_alone (s T*)^2 / f*, scaled from its 5 % step:
relative_change (s / 0.05)^2.

usage: check_flat_directions.py KITEWAKE SCENARIO OUT TOLERANCE STEP [STEP ...]
TOLERANCE: the largest relative deviation of the estimate from the re-solved
change (a step inside the range over which the active set holds)."""
import json
import os
import sys

from optimize_runs import run  # noqa: E402 (beside this script)


def held_period(text, period, warm):
    """The scenario with T held at `period` and a warm start (plain text edits
    of its optimize section)."""
    out = []
    for line in text.splitlines():
        key = line.strip().split(":")[0]
        if line.startswith("  ") and key in ("period_min", "period_max", "flat_directions"):
            continue
        out.append(line)
        if line == "optimize:":
            out += [f"  period_min: {period!r}", f"  period_max: {period!r}", f"  warm_start: {warm}"]
    return "\n".join(out) + "\n"


def main():
    kitewake, scenario, out, tol = sys.argv[1], sys.argv[2], sys.argv[3], float(sys.argv[4])
    steps = [float(s) for s in sys.argv[5:]]
    os.makedirs(out, exist_ok=True)
    base = run(kitewake, scenario, os.path.join(out, "base"))
    with open(os.path.join(out, "base", "flat_directions.json")) as f:
        flat = json.load(f)
    t = next(q for q in flat["quantities"] if q["name"] == "T")
    if not t["free"]:
        sys.exit("T is at a bound: nothing to check")
    F0, T0 = base["avg_objective"], t["value"]
    with open(scenario) as f:
        text = f.read()
    worst = 0.0
    for s in steps:
        lo, hi = t["valid_from"], t["valid_to"]
        if (lo is not None and s < lo) or (hi is not None and s > hi):
            sys.exit(f"step {s:+g} lies outside the range over which the active set holds ({lo}, {hi})")
        path = os.path.join(out, f"held_{s:+g}.yaml")
        with open(path, "w") as f:
            f.write(held_period(text, T0 * (1 + s), os.path.abspath(os.path.join(out, "base", "solution.json"))))
        held = run(kitewake, path, os.path.join(out, f"held_{s:+g}"))
        actual = held["avg_objective"] / F0 - 1
        estimate = t["relative_change"] * (s / flat["step"]) ** 2
        dev = abs(estimate - actual) / abs(actual)
        worst = max(worst, dev)
        print(f"T held {s:+.2%} off: re-solved {actual:+.4e}, estimated {estimate:+.4e} (deviation {dev:.2%}, "
              f"{held['iterations']} iterations)")
    print(f"largest deviation {worst:.2%} (tolerance {tol:.0%})")
    sys.exit(0 if worst <= tol else 1)


if __name__ == "__main__":
    main()
