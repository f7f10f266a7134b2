#!/usr/bin/env bash
# run_all.sh BUILD_DIR [OUT_DIR]: every benchmark suite (AD scalars, wake
# kernels, kite dynamics, simulation, the OCP's NLP and Ipopt iterations),
# console output and one JSON file per suite in OUT_DIR (default
# BUILD_DIR/benchmark_results). Build them first: cmake --build BUILD_DIR --target benchmarks
set -euo pipefail
build=${1:?usage: run_all.sh BUILD_DIR [OUT_DIR]}
out=${2:-$build/benchmark_results}
mkdir -p "$out"
for b in ad_scalar_benchmark wake_element_benchmark dynamics_benchmark simulation_benchmark nlp_benchmark; do
  exe=$(find "$build" -name "$b" -type f -perm -u+x | head -1)
  if [ -z "$exe" ]; then echo "run_all.sh: $b not built in $build" >&2; exit 1; fi
  echo "== $b"
  "$exe" --benchmark_out="$out/$b.json" --benchmark_out_format=json
done
echo "run_all.sh: results in $out"
