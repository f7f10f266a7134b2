#!/usr/bin/env bash
# make_optima.sh BUILD_DIR: remakes the stored optima of this folder, each the
# optimum of a shipped scenario with the wake's lifted variables left out
# (the tests lift them again from the rest): states, controls, algebraics and
# their rates at every node, the parameters and the period.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
src=$(cd "$here/../../.." && pwd)
build=${1:?usage: make_optima.sh BUILD_DIR}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for pair in single_kite_hybrid:single_kite_hybrid dual_kite_paper_a:dual_kite_case_a single_kite_trevisi:single_kite_trevisi \
    single_kite_two_loops:single_kite_two_loops; do
  scenario=${pair%%:*} name=${pair##*:}
  "$build/bin/kitewake" optimize "$src/models/$scenario.yaml" --out "$tmp/$name" > "$tmp/$name.log"
  python3 - "$tmp/$name/solution.json" "$here/$name.json" "models/$scenario.yaml" <<'PY'
import json, re, sys
s = json.load(open(sys.argv[1]))
wake = re.compile(r"^(shed\[|element\[|steady wake )|\] w_")
kept = {n: v for n, v in zip(s["names"], s["values"]) if not wake.search(n)}
json.dump({"made_by": "kitewake optimize " + sys.argv[3], "variables": kept}, open(sys.argv[2], "w"), indent=0)
PY
  echo "make_optima.sh: $name.json from $scenario.yaml"
done
