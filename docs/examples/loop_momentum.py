#!/usr/bin/env python3
"""The momentum balance of optimized crosswind orbits beside the induction
their element wake gives, as a table: a check of the wake that shares no
code with it.

Every `kitewake optimize` run of a model with an air density writes
summary.json's `momentum_balance`: the loop (wing 1's path across the wind,
per loop) as an actuator disk of area A carrying the tether force's
component along the wind T_x, its thrust coefficient C_T = T_x / (rho U^2 A /
2), momentum theory's mean induced velocity along the wind -a U from
C_T = 4 a (1 - a) (none above C_T = 1: no steady flow through the disk), and
the wake model's mean induced velocity along the wind at the wings over the
period's nodes. Far apart, the wake the OCP counts leaves out what holds the
wind back (its window, its length, or elements passed closer than their
spacing: `closest_element`). docs/validation.md, "Several loops per period",
says how far apart they may be where the element wake holds.

    python3 docs/examples/loop_momentum.py OPTIMIZE_OUT [OPTIMIZE_OUT ...]
"""
import json
import math
import os
import sys


def row(folder):
    with open(os.path.join(folder, "summary.json")) as f:
        s = json.load(f)
    m = s.get("momentum_balance")
    if m is None:
        return f"| {folder} | no momentum balance (a model without air_density or tether force) |"
    loops = len(s.get("loop_averages", [0]))
    momentum = m.get("momentum_induced_along_wind_mps")
    mom = f"{momentum:.2f} m/s" if momentum is not None else "none (C_T > 1)"
    wake = m.get("induced_along_wind_mps")
    wake = f"{wake:.2f} m/s" if wake is not None else "(no induction)"
    c = s.get("closest_element")
    close = f"{c['distance_m']:.3g} m, {c['spacings']:.2f} spacings" if c else ""
    radius = math.sqrt(m["loop_area_m2"] / math.pi)
    return (f"| {folder} | {loops} | {s['avg_tether_force_N'] / 1e3:.1f} kN | {m['thrust_N'] / 1e3:.1f} kN | "
            f"{radius:.0f} m | {m['thrust_coefficient']:.2f} | {mom} | {wake} | {close} |")


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    print("| run | K | force | T_x | loop radius | C_T | momentum -a U | element wake mean w along the wind | "
          "closest element |")
    print("|---|---|---|---|---|---|---|---|---|")
    for folder in sys.argv[1:]:
        print(row(folder))


if __name__ == "__main__":
    main()
