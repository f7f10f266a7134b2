#!/usr/bin/env bash
# sweep_mpi_kill.sh KITEWAKE SWEEP_FILE OUT_DIR COMPARE_SWEEPS
# A sweep on 3 MPI ranks survives (1) the process of a running case killed
# with SIGKILL and (2) a worker rank itself killed mid-case (mpirun
# --enable-recovery keeps the other ranks; the rank's silence exceeds the
# sweep file's rank_timeout): each time the case is reported, re-queued once
# and finished, and the table equals a serial run's.
set -uo pipefail
kw=$1; sweep=$2; out=$3; compare=$4
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
rm -rf "$out" && mkdir -p "$out"
"$kw" sweep "$sweep" --out "$out/serial" --workers 1 > "$out/serial.log" 2>&1 || { cat "$out/serial.log"; exit 1; }

# The first case process a worker rank starts (its scenario is in the rank's scratch).
case_pid() {
  for _ in $(seq 300); do
    p=$(pgrep -f "kitewake-sweep-rank.*scenario.yaml" | head -1)
    [ -n "$p" ] && { echo "$p"; return 0; }
    sleep 0.1
  done
  return 1
}

for what in case rank; do
  flags=""; [ "$what" = rank ] && flags="--enable-recovery"
  timeout 300 mpirun $flags --oversubscribe -np 3 "$kw" sweep "$sweep" --out "$out/$what" > "$out/$what.log" 2>&1 &
  job=$!
  p=$(case_pid) || { echo "no case started"; kill $job; exit 1; }
  sleep 1
  if [ "$what" = case ]; then kill -9 "$p"; else kill -9 "$(ps -o ppid= -p "$p" | tr -d ' ')"; fi
  wait $job; code=$?
  cat "$out/$what.log"
  [ $code -eq 0 ] || { echo "sweep_mpi_kill: exit $code after the $what was killed"; exit 1; }
  pattern="was killed (signal 9); re-queued"; [ "$what" = rank ] && pattern="(lost); re-queued"
  grep -qF "$pattern" "$out/$what.log" || { echo "sweep_mpi_kill: no report of the killed $what"; exit 1; }
  python3 "$compare" "$out/serial/results.csv" "$out/$what/results.csv" || exit 1
done
echo "sweep_mpi_kill: a killed case and a lost rank were re-queued and finished"
