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
restore() {
  if [ -n "$current" ] && [ -f "$current.mutation-backup" ]; then mv "$current.mutation-backup" "$current"; fi
  current=""
}
trap 'restore; exit 130' INT TERM
trap restore EXIT

missed=0
printf '| fault | file | caught by | result |\n|---|---|---|---|\n' > "$build/mutation_report.md"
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
    failed=$(printf '%s\n' "$out" | grep -cE '\*\*\*Failed|\(Failed\)' || true)
    total=$(printf '%s\n' "$out" | sed -nE 's/.*tests passed, ([0-9]+) tests failed out of ([0-9]+).*/\2/p')
    if [ "${failed:-0}" -gt 0 ]; then
      result="caught: $failed of ${total:-?} tests fail"
    else
      result="NOT CAUGHT"; missed=1
    fi
    printf '%s\n' "$out" | grep -E '\*\*\*Failed|\(Failed\)' | sed 's/^/   /'
  fi
  echo "   $result"
  printf '| %s | `%s` | `%s` | %s |\n' "$name" "$file" "$regex" "$result" >> "$build/mutation_report.md"
  restore
done
echo "== restoring the build"
cmake --build "$build" -j"$(nproc)" > "$build/mutation_build.log" 2>&1 || { echo "run.sh: the restored tree does not build" >&2; exit 1; }
cat "$build/mutation_report.md"
exit $missed
