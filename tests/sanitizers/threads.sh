#!/usr/bin/env bash
# threads.sh [BUILD_DIR]: the Python module's tests that run solves in
# Python threads, under ThreadSanitizer: a tree of its own (default
# build-tsan; the framework, the plugins and the module built with
# -fsanitize=thread), its runtime preloaded into Debian's python3 (which is
# not built with it). Fails on a race report or a failed test.
# OpenMP runs at one thread here: Debian's libgomp is not built with the
# sanitizer, so its barriers would read as races; the thread-count tests of
# the suite (bit-identical results for any count) hold the OpenMP side.
set -euo pipefail
src=$(cd "$(dirname "$0")/../.." && pwd)
build=${1:-$src/build-tsan}
cmake -S "$src" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DKITEWAKE_SANITIZE_THREADS=ON \
  -DKITEWAKE_BUILD_TESTS=OFF -DKITEWAKE_PYTHON=ON -DKITEWAKE_MPI=OFF > /dev/null
start=$SECONDS
cmake --build "$build" -j"$(nproc)" --target kitewake_python dual_kite single_kite vortex_wake steady_wake \
  convection ipopt nlopt > "$build/build.log" || { tail -n 30 "$build/build.log"; exit 1; }
echo "threads.sh: the ThreadSanitizer tree built in $((SECONDS - start)) s"
runtime=$(g++ -print-file-name=libtsan.so)
tsan="halt_on_error=1 exitcode=66 second_deadlock_stack=1"

# First the setup must see a race: a module with one planted in it.
g++ -std=c++17 -O1 -g -fsanitize=thread -shared -fPIC $(/usr/bin/python3-config --includes) \
  "$src/tests/sanitizers/planted_race.cpp" -o "$build/planted_race$(/usr/bin/python3-config --extension-suffix)"
set +e
LD_PRELOAD=$runtime TSAN_OPTIONS="$tsan" PYTHONPATH="$build" /usr/bin/python3 -c '
import threading, planted_race
threads = [threading.Thread(target=planted_race.bump) for _ in range(2)]
[t.start() for t in threads]
[t.join() for t in threads]' > "$build/planted_race.log" 2>&1
planted=$?
set -e
if [ $planted -ne 66 ] || ! grep -q "WARNING: ThreadSanitizer: data race" "$build/planted_race.log"; then
  echo "threads.sh: ThreadSanitizer did not report the planted race (exit $planted): this setup sees no races" >&2
  exit 1
fi
echo "threads.sh: the planted race is reported; now kitewake's threaded tests"

# halt_on_error: the first race fails the run; the report goes to the log.
LD_PRELOAD=$runtime OMP_NUM_THREADS=1 TSAN_OPTIONS="$tsan" \
  KITEWAKE_SOURCE="$src" PYTHONPATH="$build/python" \
  /usr/bin/python3 -m pytest -q -p no:cacheprovider "$src/tests/python/test_kitewake.py" -k threads
