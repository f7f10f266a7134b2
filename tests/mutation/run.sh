#!/usr/bin/env bash
# run.sh [BUILD_DIR]: the mutation check of docs/validation.md.
#
# Applies deliberate one-line faults to the source tree one at a time,
# rebuilds incrementally, runs the tests named to catch each fault (all of the
# fast subset, ctest -E "$slow") and expects them to FAIL; then restores the
# file (also on interrupt) and rebuilds. A fault that no named test catches is
# reported and makes the script exit 1. Not part of ctest (a rebuild per
# fault: about 6 minutes on 2 cores, docs/validation.md); README says when
# to run it.
set -uo pipefail
src=$(cd "$(dirname "$0")/../.." && pwd)
build=${1:-$src/build}
[ -f "$build/CMakeCache.txt" ] || { echo "run.sh: $build is not a configured build directory" >&2; exit 2; }

# name | file | perl substitution | ctest regex of the tests that must fail
# (each a test of the fast subset: none matches the slow pattern below).
mutations=(
  "one Radau IIA coefficient (a13: /225 -> /226)|framework/include/kitewake/sim/radau_iia_tableau.hpp|s{\(-2 \+ 3 \* s6\) / 225}{(-2 + 3 * s6) / 226}|^(RadauIIATableau\.|DaeIntegrator\.FixedSteps)"
  "tether drag dropped|models/kite_physics/tether_drag.hpp|s{const Vec3<S> d = ua \* \(cd}{const Vec3<S> d = ua * (0.0 * cd}|^(TetherDrag\.|DynamicsRowsByHand\.SingleKiteTetherDrag)"
  "dipole sign flipped (m = +Gamma w e_n)|framework/include/kitewake/kernels/vortex_dipole.hpp|s{e.normal \* \(-e.circulation \* e.width\)}{e.normal * (e.circulation * e.width)}|^(VortexDipole\.|VortexLoop\.ElementApproaches)"
  "wind-profile exponent ignored (power law with alpha = 1)|models/kite_physics/wind_profile.hpp|s{pow\(z / reference_height, exponent\)}{pow(z / reference_height, 1.0)}|^(WindProfile\.|DynamicsRowsByHand\.)"
  "filament core ignored in the Biot-Savart denominator|framework/include/kitewake/kernels/biot_savart.hpp|s{const S denom = f.c2 \+ \(core_radius \* core_radius\) \* f.r02;}{const S denom = f.c2;}|^(BiotSavart\.Regularized|VortexLoop\.Cored)"
  "role reversal: copy m credited to the tracked wing, not wing (i + m) mod 2|framework/src/ocp/periodic_ocp_wake.cpp|s{const int shedder = s.role_reversal \? \(tracked_wing \+ m\) % 2 : tracked_wing;}{const int shedder = tracked_wing;}|^OcpWakeAgainstPeriodicWake\.RoleReversal"
  "element copies one period older than they are|framework/src/ocp/periodic_ocp_wake.cpp|s{const ElementCopy cp\{node_time - sigma \+ m, shedder == observer\};}{const ElementCopy cp{node_time - sigma + m + 1, shedder == observer};}|^OcpWakeAgainstPeriodicWake\."
  "window of influence without the wrap-around of the loop|framework/include/kitewake/ocp/window_of_influence.hpp|s{d = std::min\(d, loop - d\);}{}|^OcpWakeAgainstPeriodicWake\.RoleReversal"
  "several loops: the window round the period, not round the loop|framework/src/ocp/periodic_ocp_wake.cpp|s{\\* s_.window_intervals / s_.loops_per_period;}{* s_.window_intervals;}|^OcpLoops\\."
  "continuous window centred on its window interval, not on the node's own time|framework/src/ocp/periodic_ocp_wake.cpp|s{tn \* Nw \+ observer \* half_loop}{k * Nw / N + observer * half_loop}|^ContinuousWindow\.Profile"
  "continuous window's blend not point-symmetric (its edge starting at N_f + 1/2)|framework/include/kitewake/ocp/window_of_influence.hpp|s{neighbours \+ 0.5 - 0.5 \* edge;}{neighbours + 0.5;}|^WindowOfInfluence\.(Edge|EvenlySpaced)"
  "element strength without the period (Gamma u_a / M)|framework/src/ocp/ocp_blocks.hpp|s{g.circulation \* airspeed \* T \* inv_m_}{g.circulation * airspeed * inv_m_}|^OcpWakeAgainstPeriodicWake\."
  "convection over one second, not one period|framework/src/ocp/ocp_blocks.hpp|s{uc\[0\] \* T,     uc\[1\] \* T,}{uc[0],     uc[1] * T,}|^OcpWakeAgainstPeriodicWake\."
  "steady wake: the loop's speed from the apparent wind|framework/src/ocp/steady_wake_blocks.hpp|s{w.lift_coefficient, norm\(w.velocity\)}{w.lift_coefficient, norm(w.apparent_wind)}|^(OcpSteadyWakeAgainstSteadyOrbitWake\.|OcpQuadrature\.SteadyWake)"
  "objective: Radau weights not divided by N|framework/src/ocp/periodic_ocp.cpp|s{objective_output_, rc_.weights\[j\] / N, weights_}{objective_output_, rc_.weights[j], weights_}|^OcpQuadrature\.Objective"
  "single kite: every carried wind speed reverts to the member value|models/single_kite/single_kite.cpp|s{s.wind_speed = a.theta\[settings_\],}{s.wind_speed = S(wind_.speed),}|^(dynamics/single_kite\.carried_settings_change_the_residual|DynamicsRowsByHand\.SingleKite)"
  "single kite: tether inertia m_t / 2 instead of m_t / 3|models/single_kite/single_kite.cpp|s{s.wing_mass \+ mt / 3.0}{s.wing_mass + mt / 2.0}|^DynamicsRowsByHand\.SingleKiteEveryRow"
  "single kite reeling: the l l'' term of the tether constraint dropped|models/single_kite/single_kite.cpp|s{- s.dl \* s.dl - s.l \* s.ddl;}{- s.dl * s.dl;}|^DynamicsRowsByHand\.SingleKiteReeling"
  "single kite: the tether-force limit's sign flipped|models/single_kite/single_kite.cpp|s{h\[k\+\+\] = tether_force_max_ - force;}{h[k++] = force - tether_force_max_;}|^DynamicsRowsByHand\.SingleKiteReeling"
  "dual kite: the wings' aerodynamics in the wind at node 0|models/dual_kite/dual_kite.cpp|s{wind.at\(qi\), a.induced\[i\]}{wind.at(q0), a.induced[i]}|^DynamicsRowsByHand\.DualKite"
  "dual kite: Baumgarte's damping term halved on the secondary tethers|models/dual_kite/dual_kite.cpp|s{2.0 \* k \* dot\(ri, vi\)}{k * dot(ri, vi)}|^DynamicsRowsByHand\.DualKite"
  "dual kite: anticollision sign flipped|models/dual_kite/dual_kite.cpp|s{h\[3\] = dot\(q2 - q1, q2 - q1\) - dmin \* dmin;}{h[3] = dmin * dmin - dot(q2 - q1, q2 - q1);}|^(DynamicsRowsByHand\.PathConstraints|PathConstraints\.)"
  "sensitivities: activity without the row's norm|framework/src/ocp/nlp_sensitivity.cpp|s{r.lambda\[k\], row_norm2\[k\]\)}{r.lambda[k], 1.0)}|^NlpSensitivity\.WeaklyActive"
  "growing cores: the age in seconds without its derivative by T|framework/src/ocp/ocp_blocks.hpp|s{const S period = reads_age_ \? in\[3 \+ kElementSize \+ carried_\] : S\(0.0\);}{const S period = reads_age_ ? S(value_of(in[3 + kElementSize + carried_])) : S(0.0);}|^PeriodicOcp\.WakeCoresGrowingWithAge"
  "growing cores: the age in periods read as seconds|framework/src/ocp/ocp_blocks.hpp|s{w.age = period \* age_in_periods;}{w.age = S(age_in_periods);}|^OcpWakeAgainstPeriodicWake\.TwoLoopsWithCoresGrowing"
  "gaunaa ignores the orbit's wing speed ratio|plugins/steady_wake/gaunaa.hpp|s{value_of\(op.wing_speed_ratio\) > 0}{false}|^wake/gaunaa\.steady_induction_at_the_equilibrium"
)
# The tests the fast subset leaves out (slow end-to-end runs).
slow='optimize|sweep|replay|table4|case_a|reference|benchmark'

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
caught=0
printf '| fault | file | result |\n|---|---|---|\n' > "$build/mutation_report.md"
for m in "${mutations[@]}"; do
  IFS='|' read -r name file subst regex <<< "$m"
  if ctest --test-dir "$build" -N -R "$regex" | grep -qE "Test +#[0-9]+: .*($slow)"; then
    echo "run.sh: the tests for '$name' include slow ones" >&2; missed=1
  fi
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
    caught=$((caught + 1))
  else
    out=$(ctest --test-dir "$build" -R "$regex" 2>&1)
    # The summary lists each failed test as "  NN - NAME (Failed)".
    names=$(printf '%s\n' "$out" | sed -nE 's/^[[:space:]]+[0-9]+ - (.*) \(Failed\)$/\1/p')
    total=$(printf '%s\n' "$out" | sed -nE 's/.*tests failed out of ([0-9]+).*/\1/p')
    [ -n "$total" ] || total=$(printf '%s\n' "$out" | sed -nE 's/.*tests passed, 0 tests failed out of ([0-9]+).*/\1/p')
    if [ -n "$names" ]; then
      result="caught: $(printf '%s\n' "$names" | wc -l) of ${total:-?} named tests fail: $(printf '%s\n' "$names" | paste -sd, - | sed 's/,/, /g')"
      caught=$((caught + 1))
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
# One plain closing line: faults caught (passed) and missed (failed).
echo "mutation: $caught passed, $(( ${#mutations[@]} - caught )) failed"
exit $missed
