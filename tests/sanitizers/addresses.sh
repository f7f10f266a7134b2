#!/usr/bin/env bash
# addresses.sh BUILD_DIR: the fast test subset under AddressSanitizer and
# UndefinedBehaviorSanitizer, in a tree built with KITEWAKE_SANITIZE=ON and
# the tests (tests/fuzz/ci.sh builds one: the fuzz tree, tests included).
# The subset is the mutation check's fast one (no long optimization) less
# what takes minutes under the sanitizers and has a faster sibling in it:
# - the checks of the shipped paper-size models (cli.check_shipped.*: check
#   builds their NLPs; the fuzz scenario target runs check on every shipped
#   model under the same sanitizers),
# - the quadrature comparisons of whole wake NLPs (OcpWakeAgainstPeriodicWake:
#   the transcription's derivative tests on small NLPs stay in),
# - the steady-induction derivative sweep over every scalar type
#   (trevisi_steady's scalar-type test: its value tests stay in) and the
#   time-marching convergence order run;
# and what cannot run in such a tree: the out-of-tree plugin build (the
# installed SDK is instrumented, a plain compiler's plugin does not link)
# and the Python module (python3 is not instrumented; the Python dict fuzz
# target runs the module under the sanitizers).
set -euo pipefail
build=${1:?usage: addresses.sh BUILD_DIR}
slow='optimize|sweep|replay|table4|case_a|reference|benchmark'
long_here='check_shipped|OcpWakeAgainstPeriodicWake|steady_induction_scalar_types|KiteAtRestConverges'
cannot='install\.out_of_tree_plugin|python\.module'
# UBSan reports fail the test that triggers them, as ASan's do.
UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1:${UBSAN_OPTIONS:-}" \
  ctest --test-dir "$build" --output-on-failure -j"$(nproc)" -E "$slow|$long_here|$cannot"
