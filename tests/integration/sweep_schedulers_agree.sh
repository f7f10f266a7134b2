#!/usr/bin/env bash
# sweep_schedulers_agree.sh KITEWAKE SWEEP_FILE OUT_DIR COMPARE_SWEEPS
# The same table from one local worker, two local workers, `mpirun -np 1`
# (a rank alone: local workers) and `mpirun -np 3` (rank 0 schedules, two
# ranks compute; more ranks than the 2 cores is fine); a second run resumes
# and computes nothing; a sweep interrupted after two cases (their results
# removed, as a stop leaves them) and rerun with another rank count computes
# only those two and gives the same table.
set -uo pipefail
kw=$1; sweep=$2; out=$3; compare=$4
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
rm -rf "$out" && mkdir -p "$out"
fail() { echo "sweep_schedulers_agree: $1"; exit 1; }
"$kw" sweep "$sweep" --out "$out/serial" --workers 1 > /dev/null || fail "serial run"
"$kw" sweep "$sweep" --out "$out/serial" > "$out/rerun.log" || fail "the rerun"
grep -q '4 cases, 4 finished before' "$out/rerun.log" || fail "the rerun did not resume"
"$kw" sweep "$sweep" --out "$out/workers" --workers 2 > /dev/null || fail "two workers"
mpirun -np 1 "$kw" sweep "$sweep" --out "$out/np1" > /dev/null || fail "mpirun -np 1"
mpirun --oversubscribe -np 3 "$kw" sweep "$sweep" --out "$out/np3" > "$out/np3.log" || fail "mpirun -np 3"
grep -q '3 MPI ranks (rank 0 schedules, 2 compute)' "$out/np3.log" || fail "-np 3 did not schedule over ranks"
# Interrupted after cases 0 and 2: 1 and 3 lose their results; rerun on 2 ranks.
cp -r "$out/serial" "$out/resumed"
rm "$out/resumed/cases/001/result.json" "$out/resumed/cases/003/result.json" "$out/resumed/results.csv"
mpirun --oversubscribe -np 2 "$kw" sweep "$sweep" --out "$out/resumed" > "$out/resumed.log" || fail "resumed run"
grep -q '4 cases, 2 finished before' "$out/resumed.log" || fail "the resumed run did not see two finished cases"
ran=$(grep -c '^\[' "$out/resumed.log")
[ "$ran" -eq 2 ] || fail "the resumed run computed $ran cases, not 2"
python3 "$compare" --expect-warm 2:0:0.2,3:1:0.4 "$out/serial/results.csv" "$out/workers/results.csv" \
  "$out/np1/results.csv" "$out/np3/results.csv" "$out/resumed/results.csv"
