#!/usr/bin/env python3
"""check_replay.py KITEWAKE OPT_DIR CHECK BOUND: the open-loop replay of an optimum.

`kitewake optimize` writes OPT_DIR/replay.yaml and controls.csv: the dynamics
integrated in time (Radau IIA with error control) under the optimal,
piecewise-constant controls from the optimal state at t = 0.

CHECK `follow`: one loop of the replay (no wake: the scenario must be a
no-induction optimum) against the optimizer's orbit.csv, wing by wing (with
role reversal the second half has the wings swapped). The integrator is an
independent solution of the same DAE, so the largest position difference
measures the collocation error of the transcription. BOUND in m.

CHECK `periodic_wake`: the replay as written (several loops with the wake
shed from a vortex-free start); the wake marched over the last loop against
the periodic wake of `kitewake simulate` mode periodic_orbit on that same
flown loop. Open loop the orbit is not exactly periodic (the optimum is
unstable), so the loop's closure gap bounds the agreement; BOUND is relative
to the largest induced velocity. The periodic_orbit scenario takes the
single_kite defaults for the wing (20 m^2, AR 10, e 1) and the wind
(uniform along x, `wind_speed` of the dynamics or 10 m/s).
"""
import bisect
import csv
import json
import math
import os
import re
import subprocess
import sys


def rows(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def replay_text(opt_dir, duration=None, output_interval=None):
    text = open(os.path.join(opt_dir, "replay.yaml")).read()
    if duration is not None:
        text = re.sub(r"(?m)^  duration: .*$", f"  duration: {duration!r}", text)
    if output_interval is not None:
        text = re.sub(r"(?m)^  output_interval: .*$", f"  output_interval: {output_interval!r}", text)
    return text


def run(kw, scenario, out):
    subprocess.run([kw, "simulate", scenario, "--out", out], check=True, stdout=subprocess.DEVNULL)


def loop_period(opt_dir):
    s = json.load(open(os.path.join(opt_dir, "summary.json")))
    return 2 * s["half_period_s"] if "half_period_s" in s else s["period_s"]


def position_columns(header, wing):
    """The state columns of wing `wing` (1-based): q1.x.. for two wings, q.x.. for one."""
    for prefix in (f"q{wing}", "q"):
        if f"{prefix}.x" in header:
            return [f"{prefix}.{c}" for c in "xyz"]
    raise SystemExit(f"no position columns for wing {wing}")


def follow(kw, opt_dir, bound):
    P = loop_period(opt_dir)
    scenario = os.path.join(opt_dir, "replay_one_loop.yaml")
    with open(scenario, "w") as f:
        f.write(replay_text(opt_dir, duration=P, output_interval=P / 2000))
    out = os.path.join(opt_dir, "replay_one_loop")
    run(kw, scenario, out)
    m = rows(os.path.join(out, "timeseries.csv"))
    ts = [float(r["t"]) for r in m]
    orbit = rows(os.path.join(opt_dir, "orbit.csv"))
    wings = 2 if "x2" in orbit[0] else 1

    def at(t, col):
        i = min(max(bisect.bisect_left(ts, t), 1), len(ts) - 1)
        s = (t - ts[i - 1]) / (ts[i] - ts[i - 1])
        return (1 - s) * float(m[i - 1][col]) + s * float(m[i][col])

    worst = 0.0
    for r in orbit:
        t = float(r["t"])
        for w in range(1, wings + 1):
            cols = position_columns(m[0], w)
            d = math.dist([at(t, c) for c in cols], [float(r[f"{c}{w}"]) for c in "xyz"])
            worst = max(worst, d)
    print(f"replay of one {P:.4g} s loop against the optimal orbit: largest position difference {worst:.4g} m "
          f"(bound {bound} m)")
    return 0 if worst <= bound else 1


def periodic_wake(kw, opt_dir, bound):
    P = loop_period(opt_dir)
    scenario = os.path.join(opt_dir, "replay.yaml")
    out = os.path.join(opt_dir, "replay")
    run(kw, scenario, out)
    m = rows(os.path.join(out, "timeseries.csv"))
    t_end = float(m[-1]["t"])
    loops = round(t_end / P)
    t0 = (loops - 1) * P
    last = [r for r in m if t0 - 1e-9 <= float(r["t"]) < t0 + P - 1e-9]
    cols = position_columns(m[0], 1)
    with open(os.path.join(opt_dir, "last_loop.csv"), "w") as f:
        f.write("t,x1,y1,z1,CL1,psi1\n")
        for r in last:
            f.write(",".join([repr(float(r["t"]) - t0)] + [r[c] for c in cols] + [r["CL"], r["psi"]]) + "\n")
    text = replay_text(opt_dir)
    head = text[: text.index("\nsimulate:")]
    wind = re.search(r"(?m)^  wind_speed: (\S+)", head.split("\nwake:")[0])
    cutoff = re.search(r"(?m)^  near_wake_cutoff: (\S+)", text).group(1)
    periodic_yaml = os.path.join(opt_dir, "last_loop_periodic.yaml")
    with open(periodic_yaml, "w") as f:
        f.write(head + "\nsimulate:\n  mode: periodic_orbit\n  trajectory: last_loop.csv\n"
                f"  period: {P!r}\n  wind: [{wind.group(1) if wind else 10}, 0, 0]\n"
                "  wing_area: 20\n  aspect_ratio: 10\n  span_efficiency: 1\n"
                f"  near_wake_cutoff: {cutoff}\n  periods: {loops - 0.5}\n  samples: {len(last)}\n"
                "  tolerance: 1.0e-6\n")
    run(kw, periodic_yaml, os.path.join(opt_dir, "last_loop_periodic"))
    p = rows(os.path.join(opt_dir, "last_loop_periodic", "timeseries.csv"))
    worst = largest = 0.0
    for r, q in zip(last, p):
        u = [float(q[f"u_{c}_1"]) for c in "xyz"]
        worst = max(worst, math.dist([float(r[f"induced_{c}_1"]) for c in "xyz"], u))
        largest = max(largest, math.hypot(*u))
    first = [r for r in m if abs(float(r["t"]) - t0) < 1e-6][0]
    end = m[-1]
    gap = math.dist([float(first[c]) for c in cols], [float(end[c]) for c in cols])
    print(f"loop {loops} of the replay: marched wake against the periodic wake of the flown loop: largest difference "
          f"{worst:.4g} m/s of {largest:.4g} m/s ({100 * worst / largest:.1f} %, bound {100 * bound:.0f} %); "
          f"the loop misses closing by {gap:.3g} m")
    return 0 if worst <= bound * largest else 1


def main():
    kw, opt_dir, check, bound = sys.argv[1], sys.argv[2], sys.argv[3], float(sys.argv[4])
    return {"follow": follow, "periodic_wake": periodic_wake}[check](kw, opt_dir, bound)


if __name__ == "__main__":
    sys.exit(main())
