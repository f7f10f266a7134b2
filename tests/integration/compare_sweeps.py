#!/usr/bin/env python3
"""compare_sweeps.py [--expect-warm C:P:R,...] A/results.csv B/results.csv ...: the same table.

Rows must agree in every column but timings and iteration counts (which
depend on the thread count); numbers to a relative 1e-6. With --expect-warm,
case C of the first table must have been warm-started from case P and have
taken at most R times P's iterations (the CMake file gives the measured
ratios beside the bounds).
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
    args = sys.argv[1:]
    warm = []
    if args and args[0] == "--expect-warm":
        warm = [(int(c), int(p), float(r)) for c, p, r in (pair.split(":") for pair in args[1].split(","))]
        args = args[2:]
    ref = rows(args[0])
    for c, p, ratio in warm:
        r, q = ref[c], ref[p]
        if r["warm_start"] != f"case {p}" or not int(r["iterations"]) <= ratio * int(q["iterations"]):
            print(f"case {c}: warm start '{r['warm_start']}', {r['iterations']} iterations against case {p}'s "
                  f"{q['iterations']}; expected a warm start from case {p} in at most {ratio} times as many")
            return 1
        print(f"case {c}: warm-started from case {p}, {r['iterations']} iterations against {q['iterations']} "
              f"(bound {ratio}x)")
    for other in args[1:]:
        t = rows(other)
        if len(t) != len(ref):
            print(f"{other}: {len(t)} rows, {sys.argv[1]} has {len(ref)}")
            return 1
        for r, s in zip(ref, t):
            for k in r:
                if k not in SKIP and not same(r[k], s.get(k, "")):
                    print(f"{other}: case {r['case']} column {k}: {s.get(k)} against {r[k]}")
                    return 1
    print(f"{len(args)} tables agree ({len(ref)} rows)")
    return 0

if __name__ == "__main__":
    sys.exit(main())
