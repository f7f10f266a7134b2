"""An optimum under optimize.induced_speed_max: every component of the induced
velocity at every wing and node within the bound (to the solver's tolerance),
and the bound reached somewhere (the unguarded optimum exceeds it, so a bound
that is not applied fails the first check and one applied wrongly the second).

usage: check_induced_speed_bound.py TRAJECTORY_CSV SUMMARY_JSON BOUND"""
import csv
import json
import sys

trajectory, summary, bound = sys.argv[1], sys.argv[2], float(sys.argv[3])
s = json.load(open(summary))
if s["status"] != "solved":
    sys.exit(f"{summary}: status {s['status']}")
rows = list(csv.DictReader(open(trajectory)))
cols = [c for c in rows[0] if c.startswith("w_")]
if not cols:
    sys.exit(f"{trajectory}: no induced-velocity columns")
largest = max(abs(float(r[c])) for r in rows for c in cols)
print(f"largest induced velocity component {largest:.9g} m/s, bound {bound} m/s")
if largest > bound * (1 + 1e-6):
    sys.exit("a component exceeds the bound")
# Within 3 % of it at the nodes (the active points can be shedding points
# between them, which trajectory.csv does not list: 0.198 of 0.2 m/s here).
if largest < bound * 0.97:
    sys.exit("the bound is not reached: it did not constrain the optimum")
if s["max_induced_speed_mps"] < largest:  # a speed is at least each of its components
    sys.exit("summary.json's max_induced_speed_mps is below the largest component")
