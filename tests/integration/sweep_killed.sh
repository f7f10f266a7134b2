#!/usr/bin/env bash
# sweep_killed.sh KITEWAKE SWEEP_FILE OUT_DIR
# A sweep killed with SIGKILL (which it cannot catch) takes its running cases
# with it: each child `optimize` gets SIGTERM from the kernel when its parent
# dies, and none runs on orphaned.
set -uo pipefail
kw=$1; sweep=$2; out=$3
rm -rf "$out"
"$kw" sweep "$sweep" --out "$out" --workers 2 > "$out.log" 2>&1 &
parent=$!
children=""
for _ in $(seq 200); do
  children=$(pgrep -P "$parent" || true)
  [ -n "$children" ] && break
  sleep 0.05
done
[ -n "$children" ] || { echo "sweep_killed: no case started"; kill -9 "$parent"; exit 1; }
kill -9 "$parent"
wait "$parent" 2>/dev/null
for _ in $(seq 100); do
  alive=""
  for c in $children; do kill -0 "$c" 2>/dev/null && alive="$alive $c"; done
  [ -z "$alive" ] && { echo "sweep_killed: cases$(printf ' %s' $children) ended with their sweep"; exit 0; }
  sleep 0.05
done
echo "sweep_killed: cases$alive still run 5 s after their sweep was killed"
kill -9 $alive 2>/dev/null
exit 1
