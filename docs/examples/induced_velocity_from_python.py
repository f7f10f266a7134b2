#!/usr/bin/env python3
"""Paper B Fig. 12 from Python: the induced velocity at both wings over the
loop of the case A optimum (models/dual_kite_paper_a.yaml), from the
arrays `kitewake.optimize` returns.

    PYTHONPATH=build/python python3 docs/examples/induced_velocity_from_python.py OUT.png
"""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import kitewake  # noqa: E402

root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
scenario = kitewake.load(os.path.join(root, "models", "dual_kite_paper_a.yaml"))
result = kitewake.optimize(scenario)
if result["status"] != "solved":
    sys.exit(f"optimize: {result['status']}: {result['error']}")

t = result["trajectory"]
time = t["time"] / t["period"]  # in units of the half period T (role reversal)
w = t["w"]                      # (nodes, 3 per wing): the lifted induced velocities
fig, ax = plt.subplots(figsize=(7, 4))
for i, name in enumerate(("wing 1", "wing 2")):
    wi = w[:, 3 * i:3 * i + 3]
    ax.plot(time, np.linalg.norm(wi, axis=1), "o-", ms=3, label=f"|w|, {name}")
    ax.plot(time, wi[:, 0], "--", label=f"w_x, {name}")
ax.set_xlabel("t / T")
ax.set_ylabel("induced velocity [m/s]")
s = result["summary"]
ax.set_title(f"case A optimum: {s['avg_tether_force_N'] / 1e3:.1f} kN, T = {s['half_period_s']:.2f} s")
ax.grid(alpha=0.3)
ax.legend(fontsize=8)
fig.tight_layout()
fig.savefig(sys.argv[1] if len(sys.argv) > 1 else "induced_velocity.png", dpi=120)
