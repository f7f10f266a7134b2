#!/usr/bin/env python3
"""optimize.hold: the scenario solved free, then with T and a design
parameter held at values off its optimum: the held run's summary has them
exactly, its force is no higher than the free optimum's (the held problem is
the free one restricted), and its flat_directions.json no longer lists the
held quantities as free.

usage: check_hold.py KITEWAKE SCENARIO OUT NAME=VALUE [NAME=VALUE ...]
(NAME: T or a design parameter of the model)"""
import json
import os
import sys

from optimize_runs import run  # noqa: E402 (beside this script)


def main():
    kitewake, scenario, out = sys.argv[1:4]
    held = {k: float(v) for k, v in (a.split("=") for a in sys.argv[4:])}
    os.makedirs(out, exist_ok=True)
    with open(scenario) as f:
        text = f.read()
    free = run(kitewake, scenario, os.path.join(out, "free"))
    lines = []
    for line in text.splitlines():
        lines.append(line)
        if line == "optimize:":
            lines.append("  flat_directions: true")
            lines.append("  hold: {" + ", ".join(f"{k}: {v!r}" for k, v in held.items()) + "}")
    path = os.path.join(out, "held.yaml")
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")
    h = run(kitewake, path, os.path.join(out, "held"))
    ok = True
    for k, v in held.items():
        got = h["half_period_s"] if k == "T" else h[f"{k}_m"]
        print(f"{k}: held at {v!r}, the optimum has {got!r}")
        ok &= got == v
    print(f"force: free {free['avg_tether_force_N']:.1f} N, held {h['avg_tether_force_N']:.1f} N")
    ok &= h["avg_tether_force_N"] <= free["avg_tether_force_N"] * (1 + 1e-9)
    with open(os.path.join(out, "held", "flat_directions.json")) as f:
        listed = {q["name"] for q in json.load(f)["quantities"]}
    print(f"flat_directions lists {sorted(listed)}")
    ok &= not (set(held) & listed)
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
