#!/usr/bin/env bash
# moved_binary_test.sh JUMPSWEEP SOURCE_DIR: `report` from a copy of the
# binary outside the build and source trees. The paper's values and the
# tables' sweep files are built into the binary; the source tree's
# reports/ and sweeps/ are hidden from the copy (as root, by empty mounts in
# a private mount namespace; otherwise the binary must not name them).
# `--paper-values FILE` and `--sweeps DIR` still read other copies.
set -u
JS_BUILT="$1"
SRC="$2"
if [ "$(id -u)" -eq 0 ] && [ -z "${JS_IN_MOUNT_NS:-}" ] && unshare -m true 2>/dev/null; then
  exec unshare -m env JS_IN_MOUNT_NS=1 bash "$0" "$@"
fi
tmp=$(mktemp -d)
cleanup() {
  if [ -n "${JS_IN_MOUNT_NS:-}" ]; then umount "$SRC/reports" "$SRC/sweeps" 2>/dev/null; fi
  rm -rf "$tmp"
}
trap cleanup EXIT
fail=0
check() { if eval "$2"; then echo "ok: $1"; else echo "FAIL: $1"; fail=1; fi; }

mkdir "$tmp/bin" "$tmp/work"
cp "$JS_BUILT" "$tmp/bin/jumpsweep"
JS="$tmp/bin/jumpsweep"
cd "$tmp/work" || exit 1

# A small database: Table III's conventional cell with a tiny search.
printf '{"name": "tiny", "base": {"task": "vertical", "masses": "paper", "robot": "conventional", "search.evaluations": 0, "starts": 1, "solver.max_iterations": 2, "search.polish": 0}}' >"$tmp/tiny.json"
"$JS" run "$tmp/tiny.json" --db "$tmp/small.db" --jobs 1 >/dev/null 2>&1
check "the small database has its run" "[ \"\$(sqlite3 '$tmp/small.db' 'select count(*) from runs')\" = 1 ]"

if [ -n "${JS_IN_MOUNT_NS:-}" ]; then
  mount -t tmpfs none "$SRC/reports" && mount -t tmpfs none "$SRC/sweeps"
  check "the source tree's reports/ and sweeps/ are hidden" \
        "[ ! -e '$SRC/reports/paper_values.json' ] && [ ! -e '$SRC/sweeps/table3.json' ]"
else
  echo "note: not root, the source tree stays visible; checking the binary does not name it"
fi
check "the binary names neither the source tree's reports/ nor its sweeps/" \
      "! grep -aqF -e '$SRC/reports' -e '$SRC/sweeps' '$JS'"

out=$("$JS" report table3 --db "$tmp/small.db" 2>"$tmp/err"); rc=$?
check "report table3 exits 0 ($(head -c 200 "$tmp/err"))" "[ $rc -eq 0 ]"
check "it shows the paper's value and the engine's cell" \
      "grep -q '0.1230' <<<\"\$out\" && grep -q 'missing' <<<\"\$out\" && grep -q 'conventional' <<<\"\$out\""
"$JS" report all --db "$tmp/small.db" --format csv --out "$tmp/all" >/dev/null 2>"$tmp/err"; rc=$?
check "report all (every table's built-in sweep) exits 0 ($(head -c 200 "$tmp/err"))" \
      "[ $rc -eq 0 ] && [ \$(ls '$tmp/all' | wc -l) -eq 6 ]"
"$JS" report --format html --out "$tmp/html" --db "$tmp/small.db" >/dev/null 2>"$tmp/err"; rc=$?
check "report --format html exits 0 ($(head -c 200 "$tmp/err"))" "[ $rc -eq 0 ] && [ -s '$tmp/html/index.html' ]"
check "the HTML report's shared script and style sheet come from the binary" \
      "grep -q 'jumpsweepRun' '$tmp/html/assets/report.js' && grep -q 'svg.motion' '$tmp/html/assets/report.css'"

# The overrides read other copies.
mkdir "$tmp/mine"
printf '{"name": "table3", "base": {"task": "vertical", "masses": "paper"}, "cases": [{"robot": "conventional"}]}' \
  >"$tmp/mine/table3.json"
printf '{"table3": {"jump_height_m": {"conventional": 0.4321}, "optimization_time_min": {}}}' >"$tmp/paper.json"
out=$("$JS" report table3 --db "$tmp/small.db" --paper-values "$tmp/paper.json" --sweeps "$tmp/mine" 2>"$tmp/err"); rc=$?
check "--paper-values and --sweeps are read ($(head -c 200 "$tmp/err"))" \
      "[ $rc -eq 0 ] && grep -q '0.4321' <<<\"\$out\" && ! grep -q 'monoarticular' <<<\"\$out\""
out=$("$JS" report table3 --db "$tmp/small.db" --paper-values "$tmp/nope.json" 2>&1); rc=$?
check "a missing --paper-values file is bad input (2)" "[ $rc -eq 2 ] && grep -q 'nope.json' <<<\"\$out\""
out=$("$JS" report table3 --db "$tmp/small.db" --sweeps "$tmp/nope" 2>&1); rc=$?
check "a missing --sweeps folder is bad input (2)" "[ $rc -eq 2 ] && grep -q 'nope/table3.json' <<<\"\$out\""
exit $fail
