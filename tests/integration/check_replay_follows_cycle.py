"""The open-loop replay of an optimal pumping cycle (replay.yaml, which
`optimize` writes: the model integrated in time by `simulate`'s DAE
integrator with the optimal controls held per interval) against the OCP's
own collocation trajectory, at the interval ends (output_interval = T / N,
where both have their states exactly).

The integrator and the collocation are independent discretizations of the
same DAE, so the two agree to the collocation's error until the open loop's
instability (no controller holds the cycle) amplifies it: over the first
`horizon` of the period (a share of T) the wing's position must stay within
`bound` metres and the tether length within bound / 10.

Arguments: KITEWAKE OPT_DIR OUT_DIR N HORIZON BOUND
"""
import csv
import json
import math
import re
import subprocess
import sys

kitewake, opt, out, n, horizon, bound = sys.argv[1], sys.argv[2], sys.argv[3], int(sys.argv[4]), float(sys.argv[5]), float(sys.argv[6])
T = json.load(open(opt + "/summary.json"))["period_s"]
h = T / n
text = open(opt + "/replay.yaml").read()
text = re.sub(r"(?m)^  output_interval: .*$", f"  output_interval: {h!r}", text)
ends = int(horizon * n)  # the interval ends compared
text = re.sub(r"(?m)^  duration: .*$", f"  duration: {ends * h!r}", text)
open(opt + "/replay_check.yaml", "w").write(text)
subprocess.run([kitewake, "simulate", opt + "/replay_check.yaml", "--out", out], check=True, stdout=subprocess.DEVNULL)

ocp = list(csv.DictReader(open(opt + "/trajectory.csv")))
d = len(ocp) // n
replay = {round(float(r["t"]) / h): r for r in csv.DictReader(open(out + "/timeseries.csv"))}
worst_q = worst_l = 0.0
checked = 0
for k in range(1, ends + 1):
    a, b = ocp[k * d - 1], replay[k]  # the OCP's node at tau = 1 is the interval's end
    assert abs(float(a["t"]) - float(b["t"])) < 1e-6 * T
    worst_q = max(worst_q, math.sqrt(sum((float(a[c]) - float(b[c])) ** 2 for c in ("q.x", "q.y", "q.z"))))
    worst_l = max(worst_l, abs(float(a["l"]) - float(b["l"])))
    checked += 1
print(f"{checked} interval ends over {ends * h:.1f} s: position within {worst_q:.2e} m, tether length {worst_l:.2e} m")
sys.exit(0 if checked > 0 and worst_q < bound and worst_l < bound / 10 else 1)
