#!/usr/bin/env bash
# run.sh [BUILD_DIR]: the mutation check of docs/validation.md.
#
# Applies five deliberate faults to the source tree one at a time, rebuilds
# incrementally, runs the tests named to catch each fault and expects them to
# FAIL; then restores the file (also on interrupt) and rebuilds. A fault that
# no named test catches is reported and makes the script exit 1. Not part of
# ctest (five rebuilds take minutes); run it by hand after changing a test.
set -uo pipefail
src=$(cd "$(dirname "$0")/../.." && pwd)
build=${1:-$src/build}
[ -f "$build/CMakeCache.txt" ] || { echo "run.sh: $build is not a configured build directory" >&2; exit 2; }

# name | file | perl substitution | ctest regex of the tests that must fail
mutations=(
  "one Radau IIA coefficient (a13: /225 -> /226)|framework/include/kitewake/sim/radau_iia_tableau.hpp|s{\(-2 \+ 3 \* s6\) / 225}{(-2 + 3 * s6) / 226}|^(RadauIIATableau\.|DaeIntegrator\.FixedSteps)"
  "tether drag dropped|models/kite_physics/tether_drag.hpp|s{const Vec3<S> d = ua \* \(cd}{const Vec3<S> d = ua * (0.0 * cd}|^TetherDrag\."
  "dipole sign flipped (m = +Gamma w e_n)|framework/include/kitewake/kernels/vortex_dipole.hpp|s{e.normal \* \(-e.circulation \* e.width\)}{e.normal * (e.circulation * e.width)}|^(VortexDipole\.|VortexLoop\.ElementApproaches)"
  "wind-profile exponent ignored (power law with alpha = 1)|models/kite_physics/wind_profile.hpp|s{pow\(z / reference_height, exponent\)}{pow(z / reference_height, 1.0)}|^WindProfile\."
  "filament core ignored in the Biot-Savart denominator|framework/include/kitewake/kernels/biot_savart.hpp|s{const S denom = f.c2 \+ \(core_radius \* core_radius\) \* f.r02;}{const S denom = f.c2;}|^(BiotSavart\.Regularized|VortexLoop\.Cored)"
)

current=""
# Restores the file and marks it newer than the objects built from the fault
# (the backup's timestamp predates them: without the touch the restored
# build would keep the fault).
restore() {
  if [ -n "$current" ] && [ -f "$current.mutation-backup" ]; then
    mv "$current.mutation-backup" "$current"
    touch "$current"
  fi
  current=""
}
trap 'restore; exit 130' INT TERM
trap restore EXIT

missed=0
printf '| fault | file | result |\n|---|---|---|\n' > "$build/mutation_report.md"
for m in "${mutations[@]}"; do
  IFS='|' read -r name file subst regex <<< "$m"
  current="$src/$file"
  cp "$current" "$current.mutation-backup"
  perl -0pi -e "$subst" "$current"
  if cmp -s "$current" "$current.mutation-backup"; then
    echo "run.sh: the fault '$name' did not apply to $file (the code changed?)" >&2
    restore; missed=1; continue
  fi
  echo "== $name ($file)"
  if ! cmake --build "$build" -j"$(nproc)" > "$build/mutation_build.log" 2>&1; then
    result="caught by the compiler"
  else
    out=$(ctest --test-dir "$build" -R "$regex" 2>&1)
    # The summary lists each failed test as "  NN - NAME (Failed)".
    names=$(printf '%s\n' "$out" | sed -nE 's/^[[:space:]]+[0-9]+ - (.*) \(Failed\)$/\1/p')
    total=$(printf '%s\n' "$out" | sed -nE 's/.*tests failed out of ([0-9]+).*/\1/p')
    [ -n "$total" ] || total=$(printf '%s\n' "$out" | sed -nE 's/.*tests passed, 0 tests failed out of ([0-9]+).*/\1/p')
    if [ -n "$names" ]; then
      result="caught: $(printf '%s\n' "$names" | wc -l) of ${total:-?} named tests fail: $(printf '%s\n' "$names" | paste -sd, - | sed 's/,/, /g')"
    else
      result="NOT CAUGHT (${total:-0} named tests pass)"; missed=1
    fi
  fi
  echo "   $result"
  printf '| %s | `%s` | %s |\n' "$name" "$file" "$result" >> "$build/mutation_report.md"
  restore
done
echo "== restoring the build"
cmake --build "$build" -j"$(nproc)" > "$build/mutation_build.log" 2>&1 || { echo "run.sh: the restored tree does not build" >&2; exit 1; }
cat "$build/mutation_report.md"
exit $missed
