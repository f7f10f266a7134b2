#!/usr/bin/env python3
"""check_summary.py SUMMARY.json CASE [BOUND]: the optimum against paper B's Table 4.

CASE is `ni` or `hybrid` (a column of Table 4) or the path of another
summary.json (our own reference, as for case A against the reference).

E is paper B Eq. 61: the 2-norm of the relative errors of the average tether
force and of the design parameters theta = (l_t, l_s, d_t, d_s). Exits 1 if E
exceeds the issue's bound (10 %) or the solve did not succeed.
"""
import json
import math
import sys

TABLE4 = {  # paper B Table 4 (published values)
    "ni": {"avg_tether_force_N": 8822.8e3, "avg_airspeed_mps": 189.8, "half_period_s": 1.0,
           "l_t_m": 700.0, "l_s_m": 113.5, "d_t_m": 68.7e-3, "d_s_m": 53.0e-3},
    "hybrid": {"avg_tether_force_N": 3967.5e3, "avg_airspeed_mps": 132.1, "half_period_s": 4.4,
               "l_t_m": 700.0, "l_s_m": 439.3, "d_t_m": 47.8e-3, "d_s_m": 35.1e-3},
}

def main():
    summary = json.load(open(sys.argv[1]))
    ref = TABLE4[sys.argv[2]] if sys.argv[2] in TABLE4 else json.load(open(sys.argv[2]))
    bound = float(sys.argv[3]) if len(sys.argv) > 3 else 0.10
    if summary.get("status") != "solved":
        print(f"status {summary.get('status')}")
        return 1
    for k in TABLE4["ni"]:
        v = ref[k]
        print(f"{k:20s} ours {summary[k]:12.6g}  paper {v:12.6g}  ({100 * (summary[k] - v) / v:+.2f} %)")
    keys = ["avg_tether_force_N", "l_t_m", "l_s_m", "d_t_m", "d_s_m"]
    e = math.sqrt(sum(((summary[k] - ref[k]) / ref[k]) ** 2 for k in keys))
    print(f"E (Eq. 61) = {100 * e:.2f} %  (bound {100 * bound:.0f} %)")
    return 0 if e <= bound else 1

if __name__ == "__main__":
    sys.exit(main())
