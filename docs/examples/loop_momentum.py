#!/usr/bin/env python3
"""The momentum balance of an optimized crosswind orbit, beside the induction
its element wake gives: a check of the wake that shares no code with it.

An orbit whose wings sweep a loop of area A and pull with a force whose
component along the wind is T_x is an actuator disk of thrust coefficient
C_T = T_x / (rho U^2 A / 2). Momentum theory gives its mean axial induction
a from C_T = 4 a (1 - a) (a <= 1/2), and no steady solution for C_T > 1: the
wind would be stopped. The element wake's mean axial induced velocity at the
wings (trajectory.csv's w_wing*.x, over the period) should be close to -a U
when the loop is wide and the wake counted is long; far from it, the wake the
OCP counts leaves out what holds the wind back (its window, its length, or
elements passed closer than their spacing).

    python3 docs/examples/loop_momentum.py OPTIMIZE_OUT [OPTIMIZE_OUT ...]

Each OPTIMIZE_OUT is a folder `kitewake optimize` wrote for a dual-kite or
single-kite orbit with the wind along x (the shipped models). A is the area
wing 1 encloses in the plane across the wind over the period (with role
reversal: wing 1's half period then wing 2's), divided by the number of loops
per period; T_x is the tether force along its direction from the ground
(node 0 of the dual kite, the wing of the single kite); U is the wind at the
loop's average height the run wrote to wake_replay.yaml; rho = 1.225 kg/m^3.
"""
import csv
import json
import math
import os
import sys

RHO = 1.225


def loop_wind(folder):
    """The uniform wind wake_replay.yaml gives the replay: the loop's average."""
    with open(os.path.join(folder, "wake_replay.yaml")) as f:
        lines = f.read().splitlines()
    i = next(k for k, line in enumerate(lines) if line.strip() == "wind:")
    return float(lines[i + 1].strip().lstrip("-").strip())


def shoelace(ys, zs):
    n = len(ys)
    return 0.5 * abs(sum(ys[i] * zs[(i + 1) % n] - ys[(i + 1) % n] * zs[i] for i in range(n)))


def momentum(folder):
    with open(os.path.join(folder, "trajectory.csv")) as f:
        rows = list(csv.DictReader(f))
    with open(os.path.join(folder, "summary.json")) as f:
        summary = json.load(f)
    loops = len(summary.get("loop_averages", [0]))
    dual = "q0.x" in rows[0]
    tether = "q0" if dual else "q"
    wing = ["q1", "q2"] if dual else ["q"]
    ys = [float(r[wing[0] + ".y"]) for r in rows]
    zs = [float(r[wing[0] + ".z"]) for r in rows]
    if "half_period_s" in summary and dual:  # role reversal: the loop is wing 1's half, then wing 2's
        ys += [float(r[wing[1] + ".y"]) for r in rows]
        zs += [float(r[wing[1] + ".z"]) for r in rows]
    area = shoelace(ys, zs) / loops
    thrust = 0.0
    for r in rows:
        d = [float(r[f"{tether}.{c}"]) for c in "xyz"]
        thrust += float(r["tether_force"]) * d[0] / math.sqrt(sum(v * v for v in d))
    thrust /= len(rows)
    names = [k for k in rows[0] if k.startswith("w_") and k.endswith(".x")]
    w_x = sum(float(r[k]) for r in rows for k in names) / (len(rows) * len(names))
    U = loop_wind(folder)
    ct = thrust / (0.5 * RHO * U * U * area)
    a = (1 - math.sqrt(1 - ct)) / 2 if ct <= 1 else None
    return {"force": summary["avg_tether_force_N"], "thrust": thrust, "area": area, "U": U, "C_T": ct, "a": a,
            "w_x": w_x, "loops": loops, "closest": summary.get("closest_element")}


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    print("| run | K | force | T_x | loop radius | C_T | momentum -a U | element wake mean w_x | closest element |")
    print("|---|---|---|---|---|---|---|---|---|")
    for folder in sys.argv[1:]:
        m = momentum(folder)
        mom = f"{-m['a'] * m['U']:.2f} m/s" if m["a"] is not None else "none (C_T > 1)"
        c = m["closest"]
        close = f"{c['distance_m']:.3g} m, {c['spacings']:.2f} spacings" if c else ""
        print(f"| {folder} | {m['loops']} | {m['force'] / 1e3:.1f} kN | {m['thrust'] / 1e3:.1f} kN | "
              f"{math.sqrt(m['area'] / math.pi):.0f} m | {m['C_T']:.2f} | {mom} | {m['w_x']:.2f} m/s | {close} |")


if __name__ == "__main__":
    main()
