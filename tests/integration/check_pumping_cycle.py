"""The optimal pumping cycle of models/single_kite_pumping.yaml (no induction)
against the limits its file sets, from trajectory.csv and summary.json: every
limit holds at every collocation node (optimize.path_constraints_at:
collocation_nodes), and each is active in the phase where the physics puts
it on at least 40 % of that phase's nodes (the rest are the turns between
the phases): the tether force at its maximum during the reel-out (the
wing's pull is limited, not its speed), at its minimum and the reel speed at
its fastest reel-in during the reel-in (the wing depowered), C_L at
its upper bound during reel-out. summary.json names the objective with its
unit. Arguments: OUT_DIR.
"""
import csv
import json
import sys

F_MIN, F_MAX, VA_MIN, VA_MAX, DL_MIN, DL_MAX, DDL_MAX, L_MIN, L_MAX, CL_MAX = 50, 1800, 10, 32, -15, 20, 2.4, 10, 700, 1.25
rows = list(csv.DictReader(open(sys.argv[1] + "/trajectory.csv")))
s = json.load(open(sys.argv[1] + "/summary.json"))
c = {k: [float(r[k]) for r in rows] for k in rows[0]}
tol = 1e-6
problems = []
for name, lo, hi in (("tether_force", F_MIN, F_MAX), ("airspeed", VA_MIN, VA_MAX), ("dl", DL_MIN, DL_MAX),
                     ("ddl", -DDL_MAX, DDL_MAX), ("l", L_MIN, L_MAX), ("CL", 0, CL_MAX)):
    if min(c[name]) < lo - tol * max(1, abs(lo)) or max(c[name]) > hi + tol * max(1, abs(hi)):
        problems.append(f"{name} in [{min(c[name]):.6g}, {max(c[name]):.6g}], limits [{lo}, {hi}]")
out = [i for i, dl in enumerate(c["dl"]) if dl > 0.5]
back = [i for i, dl in enumerate(c["dl"]) if dl < -0.5]


def share(nodes, test):
    return sum(1 for i in nodes if test(i)) / max(1, len(nodes))


at = lambda x, v: abs(x - v) <= 0.01 * abs(v)
shares = {
    "reel-out at F_max": share(out, lambda i: at(c["tether_force"][i], F_MAX)),
    "reel-out at C_L max": share(out, lambda i: at(c["CL"][i], CL_MAX)),
    "reel-in at F_min": share(back, lambda i: at(c["tether_force"][i], F_MIN)),
    "reel-in at the fastest reel-in": share(back, lambda i: at(c["dl"][i], DL_MIN)),
}
for k, v in shares.items():
    print(f"{k}: {v:.2f} of its nodes")
    if v < 0.4:  # the rest: the turns between the phases, where the limits let go
        problems.append(f"{k}: only {v:.2f} of the nodes")
if not out or not back:
    problems.append("no reel-out or no reel-in")
if s.get("objective") != "reel_out_power" or s.get("objective_unit") != "W" or "avg_reel_out_power_W" not in s:
    problems.append("summary.json does not name the objective with its unit")
print(f"average reel-out power {s['avg_reel_out_power_W']:.1f} W, T = {s['period_s']:.2f} s, "
      f"reel-out {len(out)} and reel-in {len(back)} of {len(rows)} nodes")
for p in problems:
    print("FAIL:", p)
sys.exit(1 if problems or s["status"] != "solved" else 0)
