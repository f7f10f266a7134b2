#!/usr/bin/env python3
"""check_summary.py SUMMARY.json CASE [E_BOUND]: the optimum against paper B's Table 4.

CASE is `ni` or `hybrid` (a column of Table 4), or the path of another
summary.json (our own reference, as for case A against the reference, paper
B Sect. 6.2: "E below 5 %"; E_BOUND replaces that 5 %, e.g. 1e-6 for a warm
start that must return to the same optimum).

E is paper B Eq. 61: the 2-norm of the relative errors of the average tether
force and of the design parameters theta = (l_t, l_s, d_t, d_s). Each
quantity's relative deviation and E must lie within the bounds below, which
are about 1.3-3x the largest deviation measured (docs/validation.md gives the
figures; the NI and hybrid optima move slightly with the BLAS kernels under
MUMPS, see there). Exits 1 otherwise, or if the solve did not succeed.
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

# Largest |relative deviation| allowed. Measured (Haswell-kernel BLAS /
# AVX-512 kernels), against Table 4:
#   ni:     force +0.05/+0.02 %, airspeed +0.23/+0.25 %, T 0 (bound), l_t 0 (bound),
#           l_s -0.07/-0.15 %, d_t -0.06/-0.05 %, d_s -0.13/-0.09 %, E 0.17/0.18 %
#   hybrid: force -0.77/-0.79 %, airspeed -1.8/-1.8 %, T +8.2/+8.6 %, l_t 0,
#           l_s +4.9/+4.8 %, d_t -2.0/-1.8 %, d_s -1.1/-0.8 %, E 5.5/5.2 %
#   case A against our reference: E 3.3/3.4 % (the paper's bound is 5 %).
BOUNDS = {
    "ni": {"avg_tether_force_N": 1.5e-3, "avg_airspeed_mps": 5e-3, "half_period_s": 1e-6, "l_t_m": 1e-6,
           "l_s_m": 3e-3, "d_t_m": 1.5e-3, "d_s_m": 3e-3, "E": 4e-3},
    "hybrid": {"avg_tether_force_N": 0.012, "avg_airspeed_mps": 0.025, "half_period_s": 0.11, "l_t_m": 1e-6,
               "l_s_m": 0.062, "d_t_m": 0.03, "d_s_m": 0.016, "E": 0.065},
    "reference": {"E": 0.05},
}
E_KEYS = ["avg_tether_force_N", "l_t_m", "l_s_m", "d_t_m", "d_s_m"]


def main():
    summary = json.load(open(sys.argv[1]))
    case = sys.argv[2]
    if case in TABLE4:
        ref, bounds, against = TABLE4[case], BOUNDS[case], "paper"
    else:
        ref, bounds, against = json.load(open(case)), dict(BOUNDS["reference"]), "reference"
        if len(sys.argv) > 3:
            bounds["E"] = float(sys.argv[3])
    if summary.get("status") != "solved":
        print(f"status {summary.get('status')}")
        return 1
    failed = []
    for k in TABLE4["ni"]:
        v = ref[k]
        d = (summary[k] - v) / v
        bound = bounds.get(k)
        mark = "" if bound is None or abs(d) <= bound else "  <-- outside the bound"
        if mark:
            failed.append(k)
        print(f"{k:20s} ours {summary[k]:12.6g}  {against} {v:12.6g}  ({100 * d:+.2f} %"
              f"{'' if bound is None else f', bound {100 * bound:.2g} %'}){mark}")
    e = math.sqrt(sum(((summary[k] - ref[k]) / ref[k]) ** 2 for k in E_KEYS))
    print(f"E (Eq. 61) = {100 * e:.2f} %  (bound {100 * bounds['E']:.2g} %)")
    if not math.isfinite(e) or e > bounds["E"]:
        failed.append("E")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
