#!/usr/bin/env bash
# run.sh FUZZ_BUILD_DIR [SECONDS] [TARGET ...]: each fuzz target for SECONDS
# (default 60) from its seed corpus: the shipped inputs of its kind plus the
# committed seeds and regression inputs (tests/fuzz/seeds/TARGET/, one file per
# finding that was fixed). New corpus entries go to FUZZ_BUILD_DIR/corpus;
# a finding is written to FUZZ_BUILD_DIR/findings; a crash, hang, memory
# blow-up or leak fails the run.
# Build the tree first (docs/fuzzing.md).
set -euo pipefail
build=${1:?usage: run.sh FUZZ_BUILD_DIR [SECONDS] [TARGET ...]}
seconds=${2:-60}
shift $(( $# >= 2 ? 2 : 1 ))
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(fuzz_scenario fuzz_sweep fuzz_csv fuzz_solution fuzz_plugin fuzz_python_dict)
src=$(cd "$(dirname "$0")/../.." && pwd)
status=0
for t in "${targets[@]}"; do
  exe=$build/bin/$t
  [ -x "$exe" ] || { echo "run.sh: $exe not built" >&2; exit 2; }
  corpus=$build/corpus/$t
  findings=$build/findings/$t
  mkdir -p "$corpus" "$findings"
  case $t in
    fuzz_scenario|fuzz_python_dict) seeds=("$src"/models/*.yaml "$src"/models/examples/*.yaml "$src"/tests/integration/configs/*.yaml) ;;
    # The shipped sweeps vary paper-size problems: checking one under the
    # sanitizers takes minutes (a case's NLP each), so the test suite's
    # small sweeps seed it.
    fuzz_sweep) seeds=($(grep -l '^vary:' "$src"/tests/integration/configs/*.yaml)) ;;
    fuzz_csv) seeds=("$src"/models/examples/*.csv $(find "$src"/tests -name "*.csv")) ;;
    fuzz_solution|fuzz_plugin) seeds=() ;;  # only their committed seeds
    *) echo "run.sh: unknown target $t" >&2; exit 2 ;;
  esac
  for f in "${seeds[@]}" "$src"/tests/fuzz/seeds/"$t"/*; do
    [ -f "$f" ] && cp "$f" "$corpus/seed_$(basename "$f")"
  done
  # The embedded Python interpreter keeps its caches and interned objects
  # for the life of the process: leak checks would report them.
  leaks=1
  [ "$t" = fuzz_python_dict ] && leaks=0
  # A hang is an input over the timeout; `check` of a paper-size model (the
  # pumping cycle's NLP) takes 20-40 s under the sanitizers, longer beside
  # another job.
  timeout=30
  case $t in fuzz_scenario|fuzz_sweep) timeout=120 ;; esac
  echo "== $t: ${seconds} s from $(ls "$corpus" | wc -l) inputs"
  # One job: a finding stops it. Inputs over 16 kB are not scenario files.
  # What the code prints goes away; libFuzzer's report goes to
  # FUZZ_BUILD_DIR/findings/TARGET.log, its last coverage line and figures
  # here (the whole end of it on a finding).
  # An undefined-behaviour report is a finding (UBSan would go on by itself).
  log=$build/findings/$t.log
  if ! ASAN_OPTIONS="detect_leaks=$leaks:${ASAN_OPTIONS:-}" UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1:${UBSAN_OPTIONS:-}" "$exe" "$corpus" -detect_leaks=$leaks -max_total_time="$seconds" -timeout=$timeout -rss_limit_mb=4096 -max_len=16384 \
       -artifact_prefix="$findings/" -print_final_stats=1 2> "$log" > /dev/null; then
    tail -n 60 "$log"
    status=1
  fi
  grep -E '^#[0-9]+.*cov: ' "$log" | tail -n 1 || true
  grep '^stat::' "$log" || true
  # Crashes, hangs, memory blow-ups and leaks fail; slow units are reported.
  if ls "$findings"/crash-* "$findings"/timeout-* "$findings"/oom-* "$findings"/leak-* > /dev/null 2>&1; then
    echo "run.sh: $t: findings in $findings" >&2
    status=1
  fi
done
exit $status
