#!/usr/bin/env bash
# Builds the libFuzzer harnesses (tests/fuzz/) with clang, AddressSanitizer
# and UndefinedBehaviorSanitizer in build-fuzz/ (FUZZ_BUILD_DIR to change
# it) and runs each for SECONDS (default 600) from its checked-in corpus
# (tests/fuzz/corpus/<harness>/, with tests/fuzz/<harness>.dict when there
# is one). Prints executions, coverage (cov: edges, ft: features) and
# crashes per harness. New corpus inputs go to build-fuzz/corpus/<harness>/,
# crash inputs to build-fuzz/crashes/, logs to build-fuzz/logs/.
# Exit 0: no crash; 1: a harness crashed (or did not build); 77: no clang
# with libFuzzer here (the CTest test fuzz_short_test is then skipped).
#   FUZZ_HARNESSES="sweep query json"  which ones, in this order
#   FUZZ_PARALLEL=2                      run two at once (an idle machine)
set -euo pipefail
cd "$(dirname "$0")/.."
SECONDS_EACH=${1:-600}
BUILD=${FUZZ_BUILD_DIR:-build-fuzz}
HARNESSES=${FUZZ_HARNESSES:-sweep query json}
PARALLEL=${FUZZ_PARALLEL:-1}

CXX_FUZZ=""
for c in clang++-14 clang++; do
  if command -v "$c" >/dev/null; then CXX_FUZZ=$(command -v "$c"); break; fi
done
probe=$(mktemp -d)
trap 'rm -rf "$probe"' EXIT
if [ -z "$CXX_FUZZ" ]; then
  echo "fuzz: skipped: no clang++ (apt-get install clang-14 libclang-rt-14-dev)"
  exit 77
fi
echo 'extern "C" int LLVMFuzzerTestOneInput(const unsigned char*, unsigned long) { return 0; }' \
  >"$probe/p.cpp"
if ! "$CXX_FUZZ" -fsanitize=fuzzer,address,undefined "$probe/p.cpp" -o "$probe/p" \
  2>"$probe/err"; then
  echo "fuzz: skipped: $CXX_FUZZ cannot link libFuzzer (apt-get install libclang-rt-14-dev)"
  sed 's/^/  /' "$probe/err" | head -5
  exit 77
fi

cmake -S . -B "$BUILD" -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER="$CXX_FUZZ" \
  -DJUMPSWEEP_FUZZ=ON -DJUMPSWEEP_BUILD_TESTS=OFF >/dev/null
nice -n 5 cmake --build "$BUILD" -j 2 --target fuzz

export ASAN_OPTIONS=${ASAN_OPTIONS:-abort_on_error=1:detect_leaks=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
mkdir -p "$BUILD/crashes" "$BUILD/logs"

# One harness: fuzz it, then summarize its log.
run_one() {
  local h=$1 log="$BUILD/logs/$1.log"
  mkdir -p "$BUILD/corpus/$h"
  local dict=()
  [ -f "tests/fuzz/$h.dict" ] && dict=(-dict="tests/fuzz/$h.dict")
  local before
  before=$(find "$BUILD/crashes" -name "$h-*" | wc -l)
  local rc=0
  nice -n 5 "$BUILD/tests/fuzz/fuzz_$h" "$BUILD/corpus/$h" "tests/fuzz/corpus/$h" "${dict[@]}" \
    -max_total_time="$SECONDS_EACH" -timeout=20 -rss_limit_mb=2048 -max_len=16384 \
    -print_final_stats=1 -artifact_prefix="$BUILD/crashes/$h-" >"$log" 2>&1 || rc=$?
  local after execs cov ft
  after=$(find "$BUILD/crashes" -name "$h-*" | wc -l)
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  cov=$(grep -o 'cov: [0-9]*' "$log" | tail -1 | cut -d' ' -f2)
  ft=$(grep -o 'ft: [0-9]*' "$log" | tail -1 | cut -d' ' -f2)
  printf 'fuzz: %-6s %ss  execs %s  cov %s  ft %s  crashes %s  (exit %s, log %s)\n' \
    "$h" "$SECONDS_EACH" "${execs:-?}" "${cov:-?}" "${ft:-?}" "$((after - before))" "$rc" "$log"
  if [ "$rc" -ne 0 ] || [ "$after" -ne "$before" ]; then
    grep -E 'ERROR|invariant failed|unexpected exception|SUMMARY|Test unit written' "$log" |
      head -8 | sed 's/^/  /'
    return 1
  fi
}

status=0
pids=()
for h in $HARNESSES; do
  if [ "$PARALLEL" -gt 1 ]; then
    run_one "$h" &
    pids+=($!)
    if [ ${#pids[@]} -ge "$PARALLEL" ]; then
      wait "${pids[0]}" || status=1
      pids=("${pids[@]:1}")
    fi
  else
    run_one "$h" || status=1
  fi
done
for p in "${pids[@]}"; do wait "$p" || status=1; done
[ $status -eq 0 ] && echo "fuzz: no crash" || echo "fuzz: FAILED (inputs in $BUILD/crashes/)"
exit $status
