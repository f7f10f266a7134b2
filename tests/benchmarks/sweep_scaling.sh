#!/usr/bin/env bash
# sweep_scaling.sh BUILD_DIR [REPEATS]: the whole-sweep wall time of
# sweep_scaling.yaml (six NI cases from the homotopy) on one and two local
# workers and on 1, 2 and 3 MPI ranks (rank 0 schedules, the others
# compute; bound to cores by Open MPI's default and unbound), the median of REPEATS runs (default 3), with /usr/bin/time.
set -euo pipefail
build=$1; repeats=${2:-3}
kw="$build/bin/kitewake"
here=$(cd "$(dirname "$0")" && pwd)
sweep="$here/sweep_scaling.yaml"
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
median() { sort -g | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }
run() {  # label, command...
  local label=$1; shift
  local times=""
  for r in $(seq "$repeats"); do
    rm -rf "$scratch/out"
    /usr/bin/time -f "%e" -o "$scratch/t" "$@" --out "$scratch/out" > /dev/null 2>&1
    times="$times $(cat "$scratch/t")"
  done
  printf '%-32s median %6.1f s  (runs:%s)\n' "$label" "$(echo $times | tr ' ' '\n' | median)" "$times"
}
run "local, 1 worker" "$kw" sweep "$sweep" --workers 1
run "local, 2 workers" "$kw" sweep "$sweep" --workers 2
run "mpirun -np 1 (local workers)" mpirun -np 1 "$kw" sweep "$sweep"
run "mpirun -np 2 (1 computing)" mpirun --oversubscribe -np 2 "$kw" sweep "$sweep"
run "mpirun -np 3 (2 computing)" mpirun --oversubscribe -np 3 "$kw" sweep "$sweep"
# Open MPI binds each rank to a core when there are no more ranks than
# cores; a sweep's rank then runs its cases on that core alone.
run "mpirun --bind-to none -np 1" mpirun --bind-to none -np 1 "$kw" sweep "$sweep"
run "mpirun --bind-to none -np 2" mpirun --bind-to none -np 2 "$kw" sweep "$sweep"
