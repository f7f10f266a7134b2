#!/usr/bin/env python3
"""Post-optimal sensitivities (optimize.sensitivities) against re-solved
optima: for each setting, the optimum re-solved at p + h and p - h from the
base's solution (tight tolerance, warm start), the central difference of the
average force, of the period and of every design parameter against sensitivities.json, for
a few steps h (the step study), and the objective's derivative by the
envelope theorem against grad f . dx (their difference times the setting's
value, against the O(1) scaled objective: at most 1e-6).

usage: check_sensitivities.py KITEWAKE SCENARIO OUT TOLERANCE SETTING=STEP[,STEP...] ...
(SETTING as in the scenario's list: dynamics.wind_speed, wake.core_radius)
The scenario's optimize section lists the settings under `sensitivities`."""
import json
import os
import sys

from optimize_runs import run  # noqa: E402 (beside this script)


def with_setting(text, setting, value, warm):
    """The scenario with SECTION.KEY = value (dynamics.wind_speed,
    wake.core_radius) and a warm start (plain text edits of the file's
    component map and optimize section)."""
    target, key = setting.split(".", 1)
    lines = text.splitlines()
    out, section = [], None
    for line in lines:
        if line and not line.startswith(" ") and line.endswith(":"):
            section = line[:-1]
        if section == target and line.strip().startswith(key + ":"):
            continue  # replaced below
        if line.strip().startswith("sensitivities:"):
            continue
        out.append(line)
        if line == target + ":":
            out.append(f"  {key}: {value!r}")
        if line == "optimize:":
            out.append(f"  warm_start: {warm}")
    return "\n".join(out) + "\n"


def main():
    kitewake, scenario, out, tol = sys.argv[1], sys.argv[2], sys.argv[3], float(sys.argv[4])
    steps = {}
    for arg in sys.argv[5:]:
        k, v = arg.split("=")
        steps[k] = [float(h) for h in v.split(",")]
    os.makedirs(out, exist_ok=True)
    run(kitewake, scenario, os.path.join(out, "base"))
    with open(os.path.join(out, "base", "sensitivities.json")) as f:
        sens = {s["setting"]: s for s in json.load(f)["sensitivities"]}
    with open(scenario) as f:
        text = f.read()
    warm = os.path.abspath(os.path.join(out, "base", "solution.json"))
    worst, worst_env = 0.0, 0.0
    for setting, hs in steps.items():
        s = sens[setting]
        key = setting.split(".", 1)[1]
        # The two derivatives of the objective (an O(1) number: the scaled
        # average), their difference over a change of the setting by its own size.
        env = abs(s["d_objective"] - s["d_objective_direct"]) * abs(s["value"])
        worst_env = max(worst_env, env)
        print(f"{setting} = {s['value']:g} {s['unit']}: d force = {s['d_avg']['tether_force']:.6g} N per {s['unit']}, "
              f"valid over [{s['valid_from']:.4g}, {s['valid_to']:.4g}]; envelope against grad f . dx "
              f"(times the setting): {env:.2e}")
        for i, h in enumerate(hs):
            res = []
            for sign in (1, -1):
                path = os.path.join(out, f"{key}_{i}_{'plus' if sign > 0 else 'minus'}.yaml")
                with open(path, "w") as f:
                    f.write(with_setting(text, setting, s["value"] + sign * h, warm))
                res.append(run(kitewake, path, path[:-5]))
            fd = (res[0]["avg_tether_force_N"] - res[1]["avg_tether_force_N"]) / (2 * h)
            rel = abs(fd / s["d_avg"]["tether_force"] - 1)
            # A design parameter's error as the error of its predicted change
            # over the step, relative to its value (its derivative may be ~0).
            # The period likewise (summary.json's half_period_s is the NLP's T).
            predicted = dict(s["d_design"], half_period_s=s["d_period_s"])
            drel = max((abs((res[0][k] - res[1][k]) / 2 - v * h) / abs(res[0][k])
                        for k, v in predicted.items() if k in res[0] and res[0][k] != 0), default=0.0)
            print(f"  h = {h:g}: central difference {fd:.6g} (relative {rel:.2e}), design parameters' and period's change {drel:.2e}; "
                  f"iterations {res[0]['iterations']}, {res[1]['iterations']}")
            if i == len(hs) // 2:
                worst = max(worst, rel, drel)
    print(f"largest relative difference at the middle steps {worst:.2e} (bound {tol}); envelope {worst_env:.2e}")
    return 0 if worst <= tol and worst_env <= 1e-6 else 1


if __name__ == "__main__":
    sys.exit(main())
