#!/usr/bin/env bash
# run_all.sh BUILD_DIR [OUT_DIR] [FILTER]: the benchmark suite (AD scalars,
# wake kernels, kite dynamics, simulation, the OCP's NLP and Ipopt
# iterations), console output and a JSON file in OUT_DIR (default
# BUILD_DIR/benchmark_results). Build it first: cmake --build BUILD_DIR --target benchmarks
set -euo pipefail
build=${1:?usage: run_all.sh BUILD_DIR [OUT_DIR] [FILTER]}
out=${2:-$build/benchmark_results}
filter=${3:-.}
mkdir -p "$out"
exe=$(find "$build" -name kitewake_benchmarks -type f -perm -u+x | head -1)
if [ -z "$exe" ]; then echo "run_all.sh: kitewake_benchmarks not built in $build" >&2; exit 1; fi
"$exe" --benchmark_filter="$filter" --benchmark_out="$out/kitewake_benchmarks.json" --benchmark_out_format=json
echo "run_all.sh: results in $out/kitewake_benchmarks.json"
