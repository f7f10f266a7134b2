"""The scripts' one way to run `kitewake optimize` and read its summary."""
import json
import os
import subprocess
import sys


def run(kitewake, scenario, out):
    """summary.json of `kitewake optimize SCENARIO --out OUT`; exits with the
    run's last error line if it fails."""
    r = subprocess.run([kitewake, "optimize", scenario, "--out", out], capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f"{scenario}: exit {r.returncode}: {r.stderr.strip().splitlines()[-1] if r.stderr else ''}")
    with open(os.path.join(out, "summary.json")) as f:
        return json.load(f)
