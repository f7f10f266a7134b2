#!/usr/bin/env python3
"""check_simulate.py CHECK OUT_DIR BOUND: figures of `kitewake simulate` runs.

CHECK `symmetry`: the dual kite on its circular orbit (periodic_orbit mode).
Wing 2 flies wing 1's path half a period later, so the two wings' mean
induced velocities, pitot velocities, loads and airspeeds in summary.json
must agree. BOUND: the largest relative difference, each mean relative to the
largest mean of its kind (velocities, forces, airspeeds).

CHECK `buildup`: the wake marched from a vortex-free start (wake_buildup
mode) against the periodic wake over the last period: summary.json's
last_period_max_difference_over_wind at most BOUND.

CHECK `marching` OUT_DIR BOUND DURATION: the DAE integrated with its wake
(time_marching mode): status ok, the run reached DURATION (s), one element
per wing and wake step, and the largest tether-length drift at most BOUND (m).

Every number read must be finite; a missing file or key fails.
"""
import csv
import json
import math
import os
import sys


def load(out_dir):
    path = os.path.join(out_dir, "summary.json")
    with open(path) as f:
        return json.load(f)


def finite(name, v):
    if not isinstance(v, (int, float)) or not math.isfinite(v):
        raise SystemExit(f"{name} = {v!r} is not a finite number")
    return v


def symmetry(out_dir, bound):
    s = load(out_dir)
    w1, w2 = s["wing1"], s["wing2"]
    if set(w1) != set(w2) or not w1:
        raise SystemExit("the two wings report different keys")
    groups = {"velocity": [k for k in w1 if "_u_" in k or k.startswith("mean_u_")],
              "force": [k for k in w1 if k.startswith("mean_F_")],
              "airspeed": [k for k in w1 if k == "mean_airspeed"]}
    if any(not g for g in groups.values()):
        raise SystemExit(f"summary.json lacks some means: {groups}")
    worst = 0.0
    for name, keys in groups.items():
        scale = max(abs(finite(k, w1[k])) for k in keys)
        for k in keys:
            d = abs(finite(k, w1[k]) - finite(k, w2[k])) / scale
            print(f"{k:18s} wing 1 {w1[k]: .12g}  wing 2 {w2[k]: .12g}  relative difference {d:.2e}")
            worst = max(worst, d)
    print(f"largest relative difference {worst:.2e} (bound {bound:.1e})")
    return 0 if worst <= bound else 1


def buildup(out_dir, bound):
    s = load(out_dir)
    d = finite("last_period_max_difference_over_wind", s["last_period_max_difference_over_wind"])
    m = finite("last_period_max_difference_mps", s["last_period_max_difference_mps"])
    print(f"last period: marched against periodic wake {m:.4g} m/s, {d:.4g} of |u_inf| (bound {bound})")
    return 0 if 0 < d <= bound else 1


def marching(out_dir, bound, duration):
    s = load(out_dir)
    t, step = finite("final_time_s", s["final_time_s"]), finite("wake_step_s", s["wake_step_s"])
    drift = finite("max_constraint_drift_m", s["max_constraint_drift_m"])
    expected = round(t / step)
    print(f"status {s['status']}, {t} s, {s['elements']} elements (expected {expected}), drift {drift:.3g} m "
          f"(bound {bound})")
    reached = abs(t - duration) <= 1e-9 * duration
    return 0 if s["status"] == "ok" and reached and s["elements"] == expected and drift <= bound else 1


def steady(out_dir, bound):
    """The circle of configs/simulate_steady_circle.yaml (R 100 m, T 10 s,
    wind 12 m/s along the axis, C_L 1, AR 10, S 200 m^2) with Gaunaa's far
    wake at the orbit's lambda, in closed form (paper T Eq. 53 with G = lambda):
    the operating point, a_far = lambda c kappa_0^2 lambda^2 / (24 d^2) and
    the induced velocity -a_far v_r along the axis at every sample."""
    s = load(out_dir)["steady_wake"]
    span, radius, wind = math.sqrt(200 * 10), 100.0, 12.0
    kappa0, lam, c = span / 2 / radius, 2 * math.pi * radius / 10 / wind, 1 / (math.pi * 10)
    d = 1 - 4 * lam / (math.pi ** 3 * 10)
    far = lam * c * kappa0 ** 2 * lam ** 2 / (24 * d * d)
    expected = {"kappa0": kappa0, "wing_speed_ratio": lam, "radius_m": radius, "wind_along_axis_mps": wind,
                "near_axial_induction": lam * c, "far_axial_induction": far}
    worst = max(abs(finite(k, s[k]) - v) / abs(v) for k, v in expected.items())
    with open(f"{out_dir}/timeseries.csv") as f:
        rows = list(csv.DictReader(f))
    worst_u = max(abs(float(r["u_x_1"]) + far * wind) / (far * wind) for r in rows)
    print(f"steady wake on the circle: largest relative error {worst:.3g} (operating point and a_far), "
          f"{worst_u:.3g} (u_x over the loop), bound {bound}")
    return 0 if worst <= bound and worst_u <= bound else 1


def series(out_dir, count):
    """wake.pvd lists `count` snapshots at increasing times, every file is
    there, and the last holds every element of the run (summary.json)."""
    import re
    with open(f"{out_dir}/wake.pvd") as f:
        entries = re.findall(r'timestep="([^"]+)" part="0" file="([^"]+)"', f.read())
    times = [float(t) for t, _ in entries]
    with open(os.path.join(out_dir, entries[-1][1])) as f:
        points = int(re.search(r"POINTS (\d+) double", f.read()).group(1))
    elements = load(out_dir)["elements"]
    ok = (len(entries) == count and all(b > a for a, b in zip(times, times[1:]))
          and all(os.path.exists(os.path.join(out_dir, e)) for _, e in entries) and points == elements)
    print(f"wake series: {len(entries)} snapshots (expected {count}), t {times[0]:.4g} .. {times[-1]:.4g} s, "
          f"last with {points} points ({elements} elements)")
    return 0 if ok else 1


def main():
    check, out_dir, bound = sys.argv[1], sys.argv[2], float(sys.argv[3])
    if check == "marching":
        return marching(out_dir, bound, float(sys.argv[4]))
    if check == "series":
        return series(out_dir, int(bound))
    return {"symmetry": symmetry, "buildup": buildup, "steady": steady}[check](out_dir, bound)


if __name__ == "__main__":
    sys.exit(main())
