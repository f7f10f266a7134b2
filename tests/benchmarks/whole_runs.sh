#!/usr/bin/env bash
# whole_runs.sh BUILD_DIR [OUT_DIR] [CASES...]: the headline optimizations as
# whole runs of `kitewake optimize` from the circular guess, one after the
# other on an otherwise idle machine, each under /usr/bin/time. Prints per
# case: Ipopt iterations, wall time of the whole run, wall per iteration, and
# where it went per iteration (from summary.json: Hessian, Jacobian, linear
# solver, the rest), the peak memory, and with the benchmarks built, MUMPS'
# factorizations (how many per iteration, the cost of each). CASES: ni, reference, case_a
# (default these three), pumping (the AP2 pumping cycle with its wake) and
# pumping_ni (the same without induction). OpenBLAS's AVX2 kernels are pinned as in the test
# suite, so that the runs take the path the documented figures take.
set -euo pipefail
build=${1:?usage: whole_runs.sh BUILD_DIR [OUT_DIR] [CASES...]}
out=${2:-$build/whole_runs}
shift $(( $# >= 2 ? 2 : 1 ))
cases=("$@")
[ ${#cases[@]} -gt 0 ] || cases=(ni reference case_a)
src=$(cd "$(dirname "$0")/../.." && pwd)
kw=$build/bin/kitewake
# Built by `cmake --build build --target benchmarks`: counts MUMPS' factorizations.
counter=$build/lib/mumps_call_counter.so
[ -x "$kw" ] || { echo "whole_runs.sh: $kw not built" >&2; exit 1; }
export OPENBLAS_CORETYPE=${OPENBLAS_CORETYPE:-Haswell}
mkdir -p "$out"
printf '%-10s %6s %9s %10s %10s %10s %10s %10s %8s\n' case iters "whole s" "s/iter" "Hess/it" "Jac/it" "linsol/it" "other/it" "peak MB"
for c in "${cases[@]}"; do
  case $c in
    ni) file=$src/models/dual_kite_paper_ni.yaml ;;
    reference) file=$src/models/dual_kite_paper_ref.yaml ;;
    case_a) file=$src/models/dual_kite_paper_a.yaml ;;
    pumping) file=$src/models/single_kite_pumping.yaml ;;
    pumping_ni) file=$out/pumping_ni.yaml
      sed 's/^  induction: true/  induction: false/' "$src/models/single_kite_pumping.yaml" > "$file" ;;
    *) echo "whole_runs.sh: unknown case '$c' (ni, reference, case_a, pumping, pumping_ni)" >&2; exit 2 ;;
  esac
  rm -f "$out/$c.mumps"
  if [ -f "$counter" ]; then
    LD_PRELOAD=$counter MUMPS_CALLS_OUT=$out/$c.mumps /usr/bin/time -f '%e %M' -o "$out/$c.time" \
      "$kw" optimize "$file" --out "$out/$c" > "$out/$c.log" 2>&1 || true
  else
    /usr/bin/time -f '%e %M' -o "$out/$c.time" "$kw" optimize "$file" --out "$out/$c" > "$out/$c.log" 2>&1 || true
  fi
  python3 - "$out/$c/summary.json" "$out/$c.time" "$c" "$out/$c.mumps" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
wall, rss_kb = open(sys.argv[2]).read().split()[-2:]
it = max(1, s["iterations"])
tot = {"hessian_s": 0.0, "jacobian_s": 0.0, "linear_solver_s": 0.0, "other_s": 0.0, "constraints_s": 0.0,
       "objective_and_gradient_s": 0.0}
have = all("time_breakdown" in st for st in s["steps"])  # older builds write no breakdown
for st in s["steps"] if have else []:
    for k in tot:
        tot[k] += st["time_breakdown"].get(k, 0.0)
other = tot["other_s"] + tot["constraints_s"] + tot["objective_and_gradient_s"]
f = (lambda v: f"{v / it:10.4f}") if have else (lambda v: f"{'-':>10}")
mumps = ""
try:  # the MUMPS calls, when the counter was preloaded
    rows = [line.split() for line in open(sys.argv[4])]
    calls = {r[0]: (int(r[1]), float(r[2])) for r in rows if r[0] in ("analysis", "factorization", "solve")}
    n, secs = calls["factorization"]
    last = dict(zip(*[iter(next(r for r in rows if r[0] == "last_factorization")[1:])] * 2))
    mumps = (f"   factorizations {n} ({n / it:.2f} per iteration, {1e3 * secs / max(1, n):.1f} ms each, "
             f"{float(last['flops']) / 1e6:.0f} Mflop and {int(last['factor_entries']) / 1e3:.0f}k factor entries "
             f"for {int(last['order'])} rows)")
except OSError:
    pass
print(f"{sys.argv[3]:<10} {s['iterations']:6d} {float(wall):9.1f} {float(wall) / it:10.4f} {f(tot['hessian_s'])} "
      f"{f(tot['jacobian_s'])} {f(tot['linear_solver_s'])} {f(other)} {int(rss_kb) / 1024:8.0f}"
      f"   ({s['status']}, {s['avg_tether_force_N'] / 1e3:.1f} kN){mumps}")
PY
done
