#!/usr/bin/env bash
# ci.sh [BUILD_DIR] [SECONDS]: what CI runs of the fuzzers: the fuzz tree
# (clang, libFuzzer, ASan and UBSan; default build-fuzz) configured and built
# with the test suite too (tests/sanitizers/addresses.sh runs its fast
# subset in the same tree), then every target for SECONDS (default 30) from
# its seeds (run.sh). Fails on a finding. docs/fuzzing.md says how to run
# them longer.
set -euo pipefail
src=$(cd "$(dirname "$0")/../.." && pwd)
build=${1:-$src/build-fuzz}
seconds=${2:-30}
CC=clang CXX=clang++ cmake -S "$src" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DKITEWAKE_FUZZ=ON \
  -DKITEWAKE_SANITIZE=ON -DKITEWAKE_BUILD_TESTS=ON -DKITEWAKE_PYTHON=ON -DKITEWAKE_MPI=OFF > /dev/null
start=$SECONDS
cmake --build "$build" -j"$(nproc)" > "$build/build.log" || { tail -n 30 "$build/build.log"; exit 1; }
echo "ci.sh: the fuzz tree built in $((SECONDS - start)) s"
bash "$src/tests/fuzz/run.sh" "$build" "$seconds"
