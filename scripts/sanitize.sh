#!/usr/bin/env bash
# Builds jumpsweep and the store and scheduler tests with AddressSanitizer and
# UndefinedBehaviorSanitizer in build-asan/ (BUILD_DIR to change it), then
# runs the tests that exercise the database's failure paths: a commit that
# fails mid-sweep (scheduler_test, disk_full_test), the store, the database
# commands on hostile files and read-only storage, and dead lease holders;
# the sweep loader, the hostile-input corpus and the crafted databases and
# unwritable outputs of database_input_test; cross-seeding, co-design
# and the robust objective (cross_seed_test, robust_test).
# Any sanitizer report fails the script.
# A full build takes ~2x a Release build (about 12 minutes on 2 cores).
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR=${BUILD_DIR:-build-asan}
flags="-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined -g"
cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" >/dev/null
nice -n 5 cmake --build "$BUILD_DIR" -j "$(nproc)" --target jumpsweep scheduler_test store_test run_queue_test \
  results_test queries_test read_only_sql_test merge_test stored_input_test sweep_test cross_seed_test robust_test
# Leaks are not what this checks: an interrupted run abandons its TBB arena
# on purpose (the process exits right after).
export ASAN_OPTIONS=detect_leaks=0:abort_on_error=0:halt_on_error=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
status=0
for t in scheduler_test store_test run_queue_test results_test queries_test read_only_sql_test \
         merge_test stored_input_test sweep_test cross_seed_test robust_test; do
  echo "== $t"
  "$BUILD_DIR/tests/$t" || status=1
done
for t in tests/store/store_cli_test.sh tests/store/readonly_storage_test.sh \
         tests/integration/dead_worker_test.sh tests/integration/disk_full_test.sh \
         tests/cli/hostile_input_test.sh tests/cli/database_input_test.sh; do
  echo "== $t"
  rc=0
  bash "$t" "$BUILD_DIR/jumpsweep" || rc=$?
  [ $rc -eq 0 ] || [ $rc -eq 77 ] || status=1
done
[ $status -eq 0 ] && echo "sanitize: no sanitizer report" || echo "sanitize: FAILED"
exit $status
