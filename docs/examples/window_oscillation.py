#!/usr/bin/env python3
"""Paper B Fig. 11 and 12 with both windows of influence, from the output
of `kitewake sweep models/sensitivity_fig11_windows.yaml`.

Fig. 12: the x component of the induced velocity at wing 1 over the loop of
the optimum, for M = 8, 12, 24, with the discrete window (Eq. 56-57) and the
continuous one, from the induced_velocity.csv of each case (the sum the
wake's rows hold, at the collocation nodes and at 16 times per interval
between them). Fig. 11: E against the CPU time per iteration, both windows.

    python3 docs/examples/window_oscillation.py SWEEP_OUT [FIG12.png [FIG11.png]]

With KITEWAKE=build/bin/kitewake in the environment, each case's orbit is
also run through `simulate periodic_orbit` (the case's wake_replay.yaml in
that mode: the continuous wake of the same hybrid model, integrated by
adaptive quadrature, no element or window; its wake as long as the OCP's
copies reach, (N_d + 1) T), and the table gives the OCP's error against it
on the same orbit: its mean over the loop (what the window and the copies
leave out) and its RMS at the nodes and between them.

Prints a table of the oscillation per case: w_x minus its first four
harmonics over the loop (the loop's own shape, which the elements and the
window's steps do not make: they repeat 2 M and 2 N_w = 16 times a loop),
as its RMS and largest value at the nodes and over all samples, and the
largest jump at an interval boundary.
"""
import csv
import json
import os
import subprocess
import sys

import numpy as np

# (discrete case's label, M, N_f, N_d); the continuous case is "cont. " + label
# ("cont. ref" for the base). The figure draws the first three and N_f 0.
CASES = [("M 8", 8, 4, 3), ("M 12", 12, 4, 3), ("base", 24, 4, 3), ("A", 8, 1, 2), ("N_f 1", 24, 1, 3),
         ("N_f 0", 24, 0, 3)]
HARMONICS = 4


def case_dirs(sweep):
    """label -> the case's output folder."""
    out = {}
    for name in sorted(os.listdir(os.path.join(sweep, "cases"))):
        d = os.path.join(sweep, "cases", name)
        with open(os.path.join(d, "result.json")) as f:
            label = json.load(f).get("label", "")
        out[label or name] = os.path.join(d, "out")
    return out


def read_profile(folder):
    with open(os.path.join(folder, "induced_velocity.csv")) as f:
        rows = list(csv.DictReader(f))
    t = np.array([float(r["t"]) for r in rows])
    node = np.array([r["node"] == "1" for r in rows])
    wx = np.array([float(r["w_wing1.x"]) for r in rows])
    with open(os.path.join(folder, "summary.json")) as f:
        half = json.load(f)["half_period_s"]
    return t, node, wx, half


def exact_profile(folder, duplicates):
    """t, u_x at wing 1 from `simulate periodic_orbit` on the case's own orbit
    (run once, kept in folder/exact), or None without KITEWAKE."""
    binary = os.environ.get("KITEWAKE")
    if not binary:
        return None
    series = os.path.join(folder, "exact", "timeseries.csv")
    if not os.path.exists(series):
        lines = []
        with open(os.path.join(folder, "wake_replay.yaml")) as f:
            for line in f:
                key = line.strip().split(":")[0]
                if key in ("steps_per_period", "vtk_snapshots"):
                    continue
                if key == "mode":
                    line = line.replace("wake_buildup", "periodic_orbit")
                elif key == "periods":
                    line = f"  periods: {(duplicates + 1) / 2}\n"  # loops of 2 T: the OCP's copies reach (N_d + 1) T
                elif key == "samples":
                    line = "  samples: 512\n"
                lines.append(line)
        with open(os.path.join(folder, "exact.yaml"), "w") as f:
            f.writelines(lines)
        subprocess.run([binary, "simulate", os.path.join(folder, "exact.yaml"), "--out", os.path.join(folder, "exact")],
                       check=True, stdout=subprocess.DEVNULL)
    with open(series) as f:
        rows = list(csv.DictReader(f))
    return np.array([float(r["t"]) for r in rows]), np.array([float(r["u_x_1"]) for r in rows])


def oscillation(t, wx, loop):
    """w_x minus its mean and first HARMONICS harmonics over the loop, fitted by
    least squares on every sample (nodes and between)."""
    phase = 2 * np.pi * t / loop
    cols = [np.ones_like(t)]
    for n in range(1, HARMONICS + 1):
        cols += [np.cos(n * phase), np.sin(n * phase)]
    A = np.stack(cols, axis=1)
    coef, *_ = np.linalg.lstsq(A, wx, rcond=None)
    return wx - A @ coef


def main():
    sweep = sys.argv[1]
    figure = sys.argv[2] if len(sys.argv) > 2 else None
    dirs = case_dirs(sweep)
    exact = bool(os.environ.get("KITEWAKE"))
    print("| M | N_f | window | oscillation RMS, nodes | largest, nodes | RMS, all samples | largest, all samples "
          "| largest jump at an interval boundary |" + (" error mean | error RMS, nodes | error RMS, all |" if exact else ""))
    print("|---|---|---|---|---|---|---|---|" + ("---|---|---|" if exact else ""))
    curves = {}
    for label, M, Nf, Nd in CASES:
        for window, key in (("discrete", label), ("continuous", "cont. ref" if label == "base" else "cont. " + label)):
            if key not in dirs:
                continue
            t, node, wx, half = read_profile(dirs[key])
            loop = 2 * half  # role reversal: the loop is two half periods
            r = oscillation(t, wx, loop)
            same = np.abs(np.diff(t)) < 1e-9 * loop
            jump = np.max(np.abs(np.diff(wx))[same]) if same.any() else 0.0
            line = (f"| {M} | {Nf} | {window} | {np.sqrt(np.mean(r[node] ** 2)):.3f} m/s | {np.max(np.abs(r[node])):.3f} m/s "
                    f"| {np.sqrt(np.mean(r ** 2)):.3f} m/s | {np.max(np.abs(r)):.3f} m/s | {jump:.3f} m/s |")
            ex = exact_profile(dirs[key], Nd)
            if ex is not None:
                # The exact profile is periodic over the loop; the OCP's samples mapped onto it.
                err = wx - np.interp(t % loop, ex[0], ex[1], period=loop)
                line += (f" {np.mean(err):+.3f} m/s | {np.sqrt(np.mean(err[node] ** 2)):.3f} m/s "
                         f"| {np.sqrt(np.mean(err ** 2)):.3f} m/s |")
                if label == "base" and window == "discrete":
                    curves["exact"] = (ex[0] / half, ex[1], None)
            print(line)
            if Nf in (4, 0):
                curves[(M, Nf, window)] = (t / half, wx, node)
    if not figure:
        return
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(3, 1, figsize=(8, 9.5), sharex=True, sharey=True)
    for ax, window in zip(axes, ("discrete", "continuous")):
        if "exact" in curves:
            x, ux, _ = curves["exact"]
            ax.plot(x, ux, "k:", lw=1.2, label="continuous wake on the M = 24 orbit (simulate periodic_orbit)")
        for i, (_, M, _, _) in enumerate(CASES[:3]):
            if (M, 4, window) not in curves:
                continue
            x, wx, node = curves[(M, 4, window)]
            ax.plot(x, wx, "-", color=f"C{i}", lw=1.2, label=f"M = {M}")
            ax.plot(x[node], wx[node], "o", color=f"C{i}", ms=2.5)
        ax.set_title(f"{window} window, N_f = 4 (lines: between the nodes; points: collocation nodes)", fontsize=10)
    # Where the window's edge is nearest the wing, N_f = 0: its steps.
    ax = axes[2]
    for i, window in enumerate(("discrete", "continuous")):
        if (24, 0, window) in curves:
            x, wx, node = curves[(24, 0, window)]
            ax.plot(x, wx, "-", color=f"C{i + 3}", lw=1.2, label=f"{window} window")
            ax.plot(x[node], wx[node], "o", color=f"C{i + 3}", ms=2.5)
    ax.set_title("M = 24, N_f = 0: the window's edge next to the wing (each on its own optimum)", fontsize=10)
    for ax in axes:
        ax.set_ylabel("w_x at wing 1 [m/s]")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7, loc="lower right")
    axes[-1].set_xlabel("t / T (T: the half period; the loop is 2 T)")
    fig.tight_layout()
    fig.savefig(figure, dpi=120)
    if len(sys.argv) > 3:
        tradeoff(sweep, sys.argv[3], plt)


def tradeoff(sweep, figure, plt):
    """E over the force and T (the paper's figures) against the CPU time per
    iteration, a marker per window; the base (E = 0 by definition) left out
    of the log scale."""
    with open(os.path.join(sweep, "results.csv")) as f:
        rows = [r for r in csv.DictReader(f) if r["status"] == "solved" and r["label"]]
    fig, ax = plt.subplots(figsize=(8, 5))
    for window, marker, colour in (("discrete", "o", "C0"), ("continuous", "s", "C3")):
        pts = [r for r in rows if r["optimize.window"] == window and r["optimize.induction"] != "false"]
        x = [float(r["cpu_per_iter_s"]) for r in pts]
        y = [100 * float(r["E_force_period"]) for r in pts]
        ax.scatter(x, y, marker=marker, facecolors="none", edgecolors=colour, s=45, label=f"{window} window")
        for r, xi, yi in zip(pts, x, y):
            ax.annotate(r["label"].replace("cont. ", ""), (xi, yi), fontsize=7, color=colour,
                        xytext=(4, 3 if window == "discrete" else -9), textcoords="offset points")
    ni = [r for r in rows if r["optimize.induction"] == "false"]
    for r in ni:
        ax.scatter([float(r["cpu_per_iter_s"])], [100 * float(r["E_force_period"])], marker="x", color="k")
        ax.annotate("NI", (float(r["cpu_per_iter_s"]), 100 * float(r["E_force_period"])), fontsize=7,
                    xytext=(4, 3), textcoords="offset points")
    ax.axhline(1.0, color="grey", lw=0.8, ls="--")
    ax.set_yscale("log")
    ax.set_xlabel("CPU time per iteration, wake steps [s]")
    ax.set_ylabel("E over the force and T [%]")
    ax.set_title("Paper B Fig. 11 with both windows (E against the reference, discrete window)", fontsize=10)
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(figure, dpi=120)


if __name__ == "__main__":
    main()
