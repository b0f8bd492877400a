#!/usr/bin/env bash
# TBB_SRC=DIR bash scripts/tsan.sh: builds the scheduler, store and
# cross-seeding tests with ThreadSanitizer in build-tsan/ (BUILD_DIR to
# change it) and runs them: the scheduler's TBB workers sharing one
# database through per-thread Stores, its lease heartbeat and its stop on a
# failed commit; the store's concurrent writers and readers (threads and
# processes); cross-seeding's parallel replays. Any report fails the script.
#
# TBB must be instrumented too. Debian's libtbb is not: its scheduler hands
# tasks between threads through its own atomics and futexes, which
# ThreadSanitizer cannot see, so every task looks racy against the thread
# that made it (249 reports in scheduler_test alone: task construction in
# task_group::run, task_arena::execute's delegated functor, parallel_for's
# range splitting and finalize, and memory reused by TBB's small-object
# pool across threads). Suppressing those would need patterns that match
# every task body's stack, hiding real races with the false ones, so this
# script uses none: it builds libtbb from oneTBB's source of the system's
# version (TBB_SRC, e.g. a checkout of tag v2021.8.0) with
# -DTBB_SANITIZE=thread and runs the tests against it (LD_LIBRARY_PATH).
# Debian's headers stay in use; the library's ABI is the same.
# The build takes about as long as the ASan one (scripts/sanitize.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR=${BUILD_DIR:-build-tsan}
JOBS=${JOBS:-$(nproc)}
TBB_SRC=${TBB_SRC:?give TBB_SRC=DIR, oneTBB source of the system TBB version (see this script)}
version() { sed -n 's/^#define TBB_VERSION_M[AI][JN]OR \([0-9]*\).*/\1/p' "$1" | paste -sd.; }
sys=$(version /usr/include/oneapi/tbb/version.h) src=$(version "$TBB_SRC/include/oneapi/tbb/version.h")
[ "$sys" = "$src" ] || { echo "tsan: TBB_SRC is TBB $src, the system headers are $sys"; exit 2; }
cmake -S "$TBB_SRC" -B "$BUILD_DIR/tbb" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DTBB_SANITIZE=thread \
  -DTBB_TEST=OFF -DTBB_EXAMPLES=OFF -DTBBMALLOC_BUILD=OFF -DTBB_STRICT=OFF >/dev/null
nice -n 5 cmake --build "$BUILD_DIR/tbb" -j "$JOBS" --target tbb
tbb_lib=$(dirname "$(find "$BUILD_DIR/tbb" -name 'libtbb.so.12' | head -1)")
flags="-fsanitize=thread -fno-omit-frame-pointer -g -O1"
cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_C_FLAGS="$flags" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=thread" >/dev/null
nice -n 5 cmake --build "$BUILD_DIR" -j "$JOBS" --target scheduler_test store_test run_queue_test cross_seed_test
export LD_LIBRARY_PATH="$PWD/$tbb_lib${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}"
export TSAN_OPTIONS="halt_on_error=1 second_deadlock_stack=1 history_size=4"
status=0
for t in scheduler_test store_test run_queue_test cross_seed_test; do
  echo "== $t"
  if ldd "$BUILD_DIR/tests/$t" | grep 'libtbb\.so' | grep -vq "$tbb_lib/"; then
    echo "tsan: $t loads an uninstrumented libtbb"; status=1; continue
  fi
  "$BUILD_DIR/tests/$t" || status=1
done
[ $status -eq 0 ] && echo "tsan: no ThreadSanitizer report" || echo "tsan: FAILED"
exit $status
