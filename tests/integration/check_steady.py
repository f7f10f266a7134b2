#!/usr/bin/env python3
"""check_steady.py CHECK OUT_DIR [ARGS]: figures of `kitewake steady` runs (paper T).

CHECK `fig15`: reference.csv of models/trevisi/fig15.yaml against the QBlade
glide ratios of paper T Sect. 5.2 (G_reference: 10.1 at C_L = 0.55, 15.1 at
1.3): each model's glide ratio to the two decimals docs/validation.md prints,
and so its deviation from QBlade to the printed percentage.

CHECK `appendix_b`: steady.csv of a Fig. 15 / App. B case: the implicit
closure below the Gaunaa model at every C_L above 0.4 (paper T App. B:
"the implicit closure model results in an underestimation of the QBlade glide
ratio, while the model from Gaunaa et al. (2020) in an overestimation"); with
ARGS `G_implicit G_gaunaa`, their values at C_L = 1.4 to the printed decimals.

Every value must be finite.
"""
import csv
import math
import os
import sys

# docs/validation.md, "Glide ratio against the QBlade wing speed ratios".
FIG15 = {
    0.55: {"G_reference": 10.1, "G_straight": 10.03, "G_explicit": 9.91, "G_implicit": 9.91,
           "G_implicit_exact": 9.94, "G_gaunaa": 9.95},
    1.3: {"G_reference": 15.1, "G_straight": 16.91, "G_explicit": 14.25, "G_implicit": 14.26,
          "G_implicit_exact": 14.16, "G_gaunaa": 15.35},
}
PRINTED = 0.006  # half a unit of the second decimal, and round-off of the row


def rows(path):
    with open(path) as f:
        out = []
        for r in csv.DictReader(f):
            v = {k: float(x) for k, x in r.items()}
            for k, x in v.items():
                if not math.isfinite(x):
                    raise SystemExit(f"{path}: {k} = {x} at C_L = {r['CL']}")
            out.append(v)
    if not out:
        raise SystemExit(f"{path}: no rows")
    return out


def fig15(out_dir):
    failed = 0
    table = {round(r["CL"], 6): r for r in rows(os.path.join(out_dir, "reference.csv"))}
    for cl, expected in FIG15.items():
        r = table[cl]
        q = r["G_reference"]
        for k, v in expected.items():
            ok = abs(r[k] - v) <= PRINTED
            failed += not ok
            print(f"C_L {cl}: {k:17s} {r[k]:.4f} (docs {v}, {100 * (r[k] / q - 1):+.1f} % against QBlade)"
                  f"{'' if ok else '  <-- differs'}")
    return 1 if failed else 0


def appendix_b(out_dir, implicit=None, gaunaa=None):
    failed = 0
    table = rows(os.path.join(out_dir, "steady.csv"))
    for r in table:
        if r["CL"] > 0.4 and not r["G_implicit"] < r["G_gaunaa"]:
            print(f"C_L {r['CL']:.3f}: implicit {r['G_implicit']:.4f} not below Gaunaa {r['G_gaunaa']:.4f}")
            failed += 1
    print(f"implicit closure below the Gaunaa model at {sum(r['CL'] > 0.4 for r in table) - failed} "
          f"of {sum(r['CL'] > 0.4 for r in table)} C_L above 0.4")
    if implicit is not None:
        r = min(table, key=lambda r: abs(r["CL"] - 1.4))
        for k, v in (("G_implicit", implicit), ("G_gaunaa", gaunaa)):
            ok = abs(r[k] - v) <= PRINTED
            failed += not ok
            print(f"C_L 1.4: {k} {r[k]:.4f} (docs {v}){'' if ok else '  <-- differs'}")
    return 1 if failed else 0


def main():
    check, out_dir = sys.argv[1], sys.argv[2]
    if check == "fig15":
        return fig15(out_dir)
    values = [float(a) for a in sys.argv[3:5]]
    return appendix_b(out_dir, *values)


if __name__ == "__main__":
    sys.exit(main())
