#!/usr/bin/env bash
# mumps_ordering_reaches_mumps.sh KITEWAKE COUNTER CONFIG OUT_DIR
# The ipopt plugin's mumps_pivot_order reaches MUMPS: a small NI problem
# solved with MUMPS' entry point stood in for by the call counter
# (tests/benchmarks/mumps_call_counter.cpp), which records the ordering MUMPS
# reports it used (INFOG(7): 4 PORD, 2 AMF). Once with the plugin's default
# (PORD) and once with `mumps_pivot_order: amf`.
set -euo pipefail
kw=$1 counter=$2 config=$3 out=$4
rm -rf "$out" && mkdir -p "$out"
sed 's/^solver: {type: ipopt,/solver: {type: ipopt, mumps_pivot_order: amf,/' "$config" > "$out/amf.yaml"
grep -q 'mumps_pivot_order: amf' "$out/amf.yaml" || { echo "could not set the ordering in $out/amf.yaml" >&2; exit 1; }
for run in default:"$config":4 amf:"$out/amf.yaml":2; do
  IFS=: read -r name file code <<< "$run"
  LD_PRELOAD=$counter MUMPS_CALLS_OUT=$out/$name.calls "$kw" optimize "$file" --out "$out/$name" > "$out/$name.log" 2>&1
  used=$(sed -n 's/.* ordering \([0-9-]*\) .*/\1/p' "$out/$name.calls")
  echo "$name: MUMPS ordered with ICNTL(7) = $used (expected $code)"
  [ "$used" = "$code" ] || exit 1
done
