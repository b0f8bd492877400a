#!/usr/bin/env bash
# A real full disk in the middle of a sweep: the database on a small tmpfs
# (in a private mount namespace, so nothing outlives the test). The commit
# that hits ENOSPC stops the run with a database error (exit 4) naming it;
# every run committed before stays complete, no claim is left behind, and
# with room again a rerun finishes with the results of an uninterrupted run.
# Needs root (mount); otherwise reports skipped (77).
set -u
JS="$1"
HERE="$(cd "$(dirname "$0")" && pwd)"
SWEEP="$HERE/sweeps/cheap_grid.json"
if [ -z "${JS_IN_MOUNT_NS:-}" ]; then
  if [ "$(id -u)" -ne 0 ] || ! unshare -m true 2>/dev/null; then
    echo "skipped: needs root and mount namespaces (unshare -m)"
    exit 77
  fi
  exec unshare -m env JS_IN_MOUNT_NS=1 bash "$0" "$@"
fi
tmp=$(mktemp -d); trap 'umount "$tmp/small" 2>/dev/null; rm -rf "$tmp"' EXIT
fail=0
check() { if eval "$2"; then echo "ok: $1"; else echo "FAIL: $1"; fail=1; fi; }
rows() {
  sqlite3 "$1" "select key, status, printf('%.17g', jump_height_m), printf('%.17g', objective), takeoff_time_s from v_results order by key"
}
N=12

"$JS" run "$SWEEP" --db "$tmp/ref.db" --jobs 2 --no-cross-seed >/dev/null 2>&1
check "reference: $N runs finished" "[ \$(sqlite3 '$tmp/ref.db' 'select count(*) from results') -eq $N ]"
# A file system with room for about half of the sweep's rows.
size=$(( ($(stat -c %s "$tmp/ref.db") * 3 / 5 + 4095) / 4096 * 4096 ))
mkdir "$tmp/small"
mount -t tmpfs -o size=$size tmpfs "$tmp/small" || { echo "FAIL: cannot mount a tmpfs"; exit 1; }
db="$tmp/small/sweep.db"

"$JS" run "$SWEEP" --db "$db" --jobs 2 --no-cross-seed >"$tmp/full.out" 2>"$tmp/full.err"; rc=$?
echo "  exit $rc: $(grep -i 'database error' "$tmp/full.err")"
check "a full disk exits 4 (database error)" "[ $rc -eq 4 ]"
check "the message names the full disk and what was kept" "grep -q 'database error: writing to .* failed: .*database or disk is full; stopped. [0-9]* run(s) committed by this process are kept' '$tmp/full.err'"
finished=$(sqlite3 "$db" "select count(*) from runs where status in ('ok', 'infeasible', 'failed')")
echo "  committed before the disk filled: $finished of $N"
check "some runs were committed, not all" "[ $finished -ge 1 ] && [ $finished -lt $N ]"
# Giving the claims back is a write too, and may find no room either: then
# the message says so, and the runs' lease names a gone process of this host
# (reclaimed at once by the next run here, and shown by status).
running=$(sqlite3 "$db" "select count(*) from runs where status = 'running'")
if grep -q 'unfinished run(s) returned to pending' "$tmp/full.err"; then
  check "no run left running (claims given back)" "[ $running -eq 0 ]"
else
  echo "  the claims could not be given back either: $running run(s) left running"
  check "the message says the claims stay with this process" "grep -q \"the $running unfinished run(s) could not be returned to pending (.*full): they stay leased by this process, and the next run on this host reclaims them at once\" '$tmp/full.err'"
  check "status warns about them" "\"$JS\" status --db '$db' | grep -q \"warning: $running run(s) 'running' under the lease of a process on this host that is gone\""
fi
check "every committed run is complete" "[ \$(sqlite3 '$db' 'select count(*) from results') -eq $finished ] && [ \$(sqlite3 '$db' 'select count(distinct run_key) from samples') -eq $finished ]"
check "integrity_check ok" "[ \"\$(sqlite3 '$db' 'pragma integrity_check')\" = ok ]"

mount -o remount,size=64m "$tmp/small"
"$JS" run "$SWEEP" --db "$db" --jobs 2 --no-cross-seed >/dev/null 2>&1; rc=$?
check "with room again, a rerun exits 0" "[ $rc -eq 0 ]"
check "and its results equal the uninterrupted run's" "[ \"\$(rows '$db')\" = \"\$(rows '$tmp/ref.db')\" ]"
exit $fail
