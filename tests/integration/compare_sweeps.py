#!/usr/bin/env python3
"""compare_sweeps.py A/results.csv B/results.csv ...: the same table.

Rows must agree in every column but timings and iteration counts (which
depend on the thread count); numbers to a relative 1e-6.
"""
import csv
import sys

SKIP = {"cpu_s", "cpu_per_iter_s", "wall_per_iter_s", "iterations", "final_nlp_iterations"}

def rows(path):
    with open(path) as f:
        return list(csv.DictReader(f))

def same(a, b):
    try:
        x, y = float(a), float(b)
        return abs(x - y) <= 1e-6 * max(1.0, abs(x), abs(y))
    except ValueError:
        return a == b

def main():
    ref = rows(sys.argv[1])
    for other in sys.argv[2:]:
        t = rows(other)
        if len(t) != len(ref):
            print(f"{other}: {len(t)} rows, {sys.argv[1]} has {len(ref)}")
            return 1
        for r, s in zip(ref, t):
            for k in r:
                if k not in SKIP and not same(r[k], s.get(k, "")):
                    print(f"{other}: case {r['case']} column {k}: {s.get(k)} against {r[k]}")
                    return 1
    print(f"{len(sys.argv) - 1} tables agree ({len(ref)} rows)")
    return 0

if __name__ == "__main__":
    sys.exit(main())
