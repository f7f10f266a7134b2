"""The optimal pumping cycle of tests/integration/pumping_loyd.yaml (no gravity,
no tether mass or drag, uniform wind) against what the physics allows,
computed here from trajectory.csv alone:

1. Energy: over a period the kinetic energy returns, so the average winch
   power F l' equals the aerodynamic power on the wing,
       <F l'> = v_w <F cos theta> - <D |u_a|>,
   (theta: the tether's angle to the wind; the inertial term m <a> . v_w
   vanishes by periodicity, and D |u_a| = rho S C_D |u_a|^3 / 2 is what drag
   takes from the apparent wind).
2. Loyd's limit for a free kite: per instant the aerodynamic power is at most
   (2/27) rho S C* v_w^3 with C* = max over C_L of (C_L^2 + C_D^2)^(3/2) / C_D^2
   (the crosswind optimum, C_L (C_L/C_D)^2 for a slender wing), so the
   average is too.
3. The limit corrected by the orbit's cosine losses, (2/27) rho S C*
   v_w^3 <cos^3 theta>, which holds for a kite in quasi-steady flight; the
   optimum approaches it up to the reel-in's share of the cycle and the
   reel-out speed's departure from v_w cos theta / 3.

Averages use the Radau quadrature of the collocation nodes (the weights
solved here from the node times). Arguments: OUT_DIR.
"""
import csv
import json
import math
import sys

RHO, S, AR, E, CD0, CL_MAX, VW = 1.225, 3.0, 10.08, 0.875, 0.0150, 1.25, 6.0  # pumping_loyd.yaml

out = sys.argv[1]
rows = list(csv.DictReader(open(out + "/trajectory.csv")))
summary = json.load(open(out + "/summary.json"))
T = summary["period_s"]
col = {k: [float(r[k]) for r in rows] for k in rows[0]}


def solve(a, b):
    n = len(b)
    m = [row[:] + [b[i]] for i, row in enumerate(a)]
    for i in range(n):
        p = max(range(i, n), key=lambda r: abs(m[r][i]))
        m[i], m[p] = m[p], m[i]
        for r in range(n):
            if r != i:
                f = m[r][i] / m[i][i]
                m[r] = [x - f * y for x, y in zip(m[r], m[i])]
    return [m[i][n] / m[i][i] for i in range(n)]


# Radau weights from the first interval's node times (the nodes tau_j in (0, 1]).
N = 48
h = T / N
d = len(rows) // N
tau = [t / h for t in col["t"][:d]]
b = solve([[x**m for x in tau] for m in range(d)], [1.0 / (m + 1) for m in range(d)])
w = [b[n % d] / N for n in range(len(rows))]


def avg(values):
    return sum(wi * v for wi, v in zip(w, values))


cos = [x / math.sqrt(x * x + y * y + z * z) for x, y, z in zip(col["q.x"], col["q.y"], col["q.z"])]
cd = [CD0 + cl * cl / (math.pi * AR * E) for cl in col["CL"]]
power = avg([f * dl for f, dl in zip(col["tether_force"], col["dl"])])
aero = VW * avg([f * c for f, c in zip(col["tether_force"], cos)]) - avg(
    [0.5 * RHO * S * c * u**3 for c, u in zip(cd, col["airspeed"])])


def c_of(cl):
    c = CD0 + cl * cl / (math.pi * AR * E)
    return (cl * cl + c * c) ** 1.5 / c**2


c_star = max(c_of(CL_MAX * i / 10000) for i in range(1, 10001))
loyd = 2 / 27 * RHO * S * c_star * VW**3
corrected = loyd * avg([max(c, 0.0) ** 3 for c in cos])
out_share = sum(wi for wi, dl in zip(w, col["dl"]) if dl > 0)
speed_ratio = avg([dl / (VW * c) * f * dl for dl, c, f in zip(col["dl"], cos, col["tether_force"]) if dl > 0]) / avg(
    [f * dl for dl, f in zip(col["dl"], col["tether_force"]) if dl > 0])
print(f"average power {power:.1f} W (summary.json {summary['avg_objective']:.1f} W), T = {T:.2f} s")
print(f"energy: aerodynamic power {aero:.1f} W, difference {(aero - power) / power:.2e}")
print(f"Loyd, free kite: {loyd:.1f} W (C* = {c_star:.1f}); ratio {power / loyd:.3f}")
print(f"Loyd with the orbit's cosine losses: {corrected:.1f} W; ratio {power / corrected:.3f}")
print(f"reel-out share of the cycle {out_share:.3f}; power-weighted reel-out speed / (v_w cos theta) {speed_ratio:.3f}")
ok = (summary["status"] == "solved" and abs(power - summary["avg_objective"]) < 1e-6 * power
      and abs(aero - power) < 1e-4 * power and power < loyd and 0.75 * corrected < power < corrected)
sys.exit(0 if ok else 1)
