#!/usr/bin/env python3
"""check_finite.py FILE.csv...: each CSV exists, has a header and at least one
row, and every field that parses as a number is finite (no nan, no inf).
Exits 1 naming the first offending file, row and column."""
import csv
import math
import sys


def check(path):
    try:
        f = open(path)
    except OSError as e:
        return f"{path}: {e.strerror}"
    with f:
        reader = csv.reader(f)
        header = next(reader, None)
        if not header:
            return f"{path}: empty"
        n = 0
        for n, row in enumerate(reader, start=1):
            if len(row) != len(header):
                return f"{path}:{n + 1}: {len(row)} fields, the header has {len(header)}"
            for name, text in zip(header, row):
                try:
                    v = float(text)
                except ValueError:
                    continue
                if not math.isfinite(v):
                    return f"{path}:{n + 1}: column '{name}' is {text}"
        if n == 0:
            return f"{path}: no rows"
    return None


def main():
    for path in sys.argv[1:]:
        problem = check(path)
        if problem:
            print(problem)
            return 1
    print(f"{len(sys.argv) - 1} file(s) finite")
    return 0


if __name__ == "__main__":
    sys.exit(main())
