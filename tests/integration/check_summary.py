#!/usr/bin/env python3
"""check_summary.py SUMMARY.json CASE [E_BOUND]: the optimum against paper B's Table 4.

CASE is `ni`, `hybrid` or `paper_code` (a column of Table 4; paper_code is
the hybrid column reached with the paper code's modelling choices), or the path of another
summary.json (our own reference, as for case A against the reference, paper
B Sect. 6.2: "E below 5 %"; E_BOUND replaces that 5 %, e.g. 1e-6 for a warm
start that must return to the same optimum).

E is paper B Eq. 61: the 2-norm of the relative errors of the average tether
force and of the design parameters theta = (l_t, l_s, d_t, d_s). Each
quantity's relative deviation and E must lie within the bounds below, which
are about 1.3-3x the largest deviation measured (docs/validation.md gives the
figures). With the wake, the main tether's diameter d_t is not determined by
the problem: above its stress bound the average force hardly depends on it
(docs/validation.md: two local optima, 46.6 and 55.8 mm, 0.02 % apart in
force, which round-off chooses between), so there E is reported with d_t and
asserted without it. Exits 1 if a bound is exceeded or the solve did not
succeed.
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

# Largest |relative deviation| allowed. Measured, against Table 4:
#   ni:     force +0.05/+0.02/-0.00 %, airspeed +0.23/+0.25/+0.26 %, T 0 (bound), l_t 0 (bound),
#           l_s -0.07/-0.15/-0.20 %, d_t -0.06/-0.05/-0.07 %, d_s -0.13/-0.09/-0.08 %, E 0.17/0.18/0.22 %
#           (three homotopy paths: monotone barrier, AVX2 and AVX-512 BLAS kernels; adaptive barrier)
#   hybrid: force -0.77/-0.79/-0.84 %, airspeed -1.8/-1.8/-1.6 %, T +8.2/+8.6/+7.9 %, l_t 0,
#           l_s +4.9/+4.8/+4.8 %, d_s -1.1/-0.8/-1.5 %; E without d_t 5.0-5.1 % on every path
#           (session 9, MUMPS' PORD ordering: force -0.93 %, airspeed -1.8 %, T +8.5 %, l_s +4.7 %,
#           d_s -1.0 %, E without d_t 4.87 %; case A against it 3.41 %; paper_code 2.57 %)
#           (d_t 46.6-47.0 mm or 55.8-57.1 mm: not asserted, see above)
#   case A against our reference: E without d_t 3.4-3.5 % (the paper's bound is 5 % on E).
#   paper_code (dual_kite_paper_code.yaml, the hybrid column with every choice of the paper's own
#           code): force -0.79 %, airspeed -1.4 %, T +7.7 %, l_s +2.7 %, d_s -1.3 %, E without d_t 3.1 %
#           (our reference: 5.45 %; the wake convected along the wind alone gives 1.2 %)
BOUNDS = {
    "ni": {"avg_tether_force_N": 1.5e-3, "avg_airspeed_mps": 5e-3, "half_period_s": 1e-6, "l_t_m": 1e-6,
           "l_s_m": 3e-3, "d_t_m": 1.5e-3, "d_s_m": 3e-3, "E": 4e-3},
    "hybrid": {"avg_tether_force_N": 0.012, "avg_airspeed_mps": 0.025, "half_period_s": 0.11, "l_t_m": 1e-6,
               "l_s_m": 0.062, "d_s_m": 0.02, "E_without_d_t": 0.065},
    "paper_code": {"avg_tether_force_N": 0.012, "avg_airspeed_mps": 0.025, "half_period_s": 0.10, "l_t_m": 1e-6,
                   "l_s_m": 0.04, "d_s_m": 0.02, "E_without_d_t": 0.04},
    "reference": {"E_without_d_t": 0.05},
}
TABLE4["paper_code"] = TABLE4["hybrid"]  # the same column, reached with the paper code's choices
E_KEYS = ["avg_tether_force_N", "l_t_m", "l_s_m", "d_t_m", "d_s_m"]


def main():
    summary = json.load(open(sys.argv[1]))
    case = sys.argv[2]
    if case in TABLE4:
        ref, bounds, against = TABLE4[case], BOUNDS[case], "paper"
    else:
        ref, bounds, against = json.load(open(case)), dict(BOUNDS["reference"]), "reference"
        if len(sys.argv) > 3:
            bounds = {"E": float(sys.argv[3])}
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
    for name, keys in (("E", E_KEYS), ("E_without_d_t", [k for k in E_KEYS if k != "d_t_m"])):
        e = math.sqrt(sum(((summary[k] - ref[k]) / ref[k]) ** 2 for k in keys))
        bound = bounds.get(name)
        ok = bound is None or (math.isfinite(e) and e <= bound)
        if not ok:
            failed.append(name)
        label = "E (Eq. 61)" if name == "E" else "E without d_t"
        print(f"{label} = {100 * e:.2f} %  ({'not asserted' if bound is None else f'bound {100 * bound:.2g} %'})"
              f"{'' if ok else '  <-- outside the bound'}")
    # The reading of Eq. 61 that gives paper B's 145 % for NI from its Table 4
    # (the force and T alone; docs/validation.md): reported, not asserted.
    keys = ["avg_tether_force_N", "half_period_s"]
    e = math.sqrt(sum(((summary[k] - ref[k]) / ref[k]) ** 2 for k in keys))
    print(f"E over the force and T (the paper's figures) = {100 * e:.2f} %  (not asserted)")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
