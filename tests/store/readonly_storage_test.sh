#!/usr/bin/env bash
# Read commands on read-only storage, on real files: a read-only mount (as
# root, in a private mount namespace) or a read-only directory (otherwise).
# Every read command works there (WAL needs a -shm index SQLite cannot
# create: the file is read as immutable when no -wal holds pending changes,
# with -wal and -shm present it is read with them, and with a -wal but no
# -shm it refuses rather than show stale data); writing commands fail with
# a database error (4) that says so. Where writing is possible, read
# commands leave no -wal and -shm behind, unless a writer still has them.
set -u
JS="$1"
if [ "$(id -u)" -eq 0 ] && [ -z "${JS_IN_MOUNT_NS:-}" ]; then
  if ! unshare -m true 2>/dev/null; then
    echo "skipped: root without mount namespaces (a read-only directory does not stop root)"
    exit 77
  fi
  exec unshare -m env JS_IN_MOUNT_NS=1 bash "$0" "$@"
fi
tmp=$(mktemp -d)
ro_dirs=()
cleanup() {
  for d in "${ro_dirs[@]}"; do umount "$d" 2>/dev/null; chmod -R u+w "$d" 2>/dev/null; done
  rm -rf "$tmp"
}
trap cleanup EXIT
fail=0
check() { if eval "$2"; then echo "ok: $1"; else echo "FAIL: $1"; fail=1; fi; }
make_ro() {  # make directory $1 (and its files) read-only
  ro_dirs+=("$1")
  if [ "$(id -u)" -eq 0 ]; then
    mount --bind "$1" "$1" && mount -o remount,bind,ro "$1"
  else
    chmod a-w "$1"/* "$1"
  fi
}
no_journal_files() { [ ! -e "$1-wal" ] && [ ! -e "$1-shm" ]; }

printf '{"name": "tiny", "base": {"search.evaluations": 0, "starts": 1, "solver.max_iterations": 2, "search.polish": 0}, "grid": {"spring.stiffness": [1000, 2000]}}' >"$tmp/tiny.json"
"$JS" run "$tmp/tiny.json" --db "$tmp/good.db" --jobs 1 >/dev/null 2>&1
key=$(sqlite3 "$tmp/good.db" "select key from runs order by key limit 1")
check "the fixture is a WAL database with no -wal or -shm left" "[ \"\$(sqlite3 '$tmp/good.db' 'pragma journal_mode')\" = wal ] && no_journal_files '$tmp/good.db'"

# reads DB: every read command on DB; prints "name rc" lines, output in $tmp/r_name.*
reads() {
  local db=$1
  "$JS" status --db "$db" >"$tmp/r_status.out" 2>"$tmp/r_status.err"; echo "status $?"
  "$JS" query --db "$db" --format csv >"$tmp/r_query.out" 2>"$tmp/r_query.err"; echo "query $?"
  "$JS" export "$key" --db "$db" >"$tmp/r_export.out" 2>"$tmp/r_export.err"; echo "export $?"
  "$JS" report table3 --db "$db" >"$tmp/r_report.out" 2>"$tmp/r_report.err"; echo "report $?"
  "$JS" sql "select count(*) from runs" --db "$db" --format csv >"$tmp/r_sql.out" 2>"$tmp/r_sql.err"; echo "sql $?"
  "$JS" run "$tmp/tiny.json" --dry-run --db "$db" >"$tmp/r_dry.out" 2>"$tmp/r_dry.err"; echo "dry $?"
}
all_ok() {  # all_ok DB: every read command exits 0 with the right output
  local bad=""
  while read -r name rc; do [ "$rc" -eq 0 ] || bad="$bad $name=$rc($(head -c 150 "$tmp/r_$name.err"))"; done < <(reads "$1")
  grep -q "2 runs: .*ok 0" "$tmp/r_status.out" || grep -q "2 runs:" "$tmp/r_status.out" || bad="$bad status-output"
  [ "$(tail -n 1 "$tmp/r_sql.out")" = 2 ] || bad="$bad sql-output"
  [ "$(wc -l <"$tmp/r_export.out")" -eq 102 ] || bad="$bad export-output"
  grep -q "0 to run, 2 cached" "$tmp/r_dry.out" || bad="$bad dry-run-output"
  [ -z "$bad" ] || echo " $bad"
  [ -z "$bad" ]
}

# 1. Read-only storage, the database file alone (no -wal).
mkdir "$tmp/ro1"; cp "$tmp/good.db" "$tmp/ro1/"
make_ro "$tmp/ro1"
check "read-only storage: every read command works" "all_ok '$tmp/ro1/good.db'"
"$JS" run "$tmp/tiny.json" --db "$tmp/ro1/good.db" --retry-failed >/dev/null 2>"$tmp/w.err"; rc=$?
check "read-only storage: run exits 4 saying it is read-only" "[ $rc -eq 4 ] && grep -q 'database error: cannot write to .*read-only' '$tmp/w.err'"
"$JS" validate "$key" --db "$tmp/ro1/good.db" --no-mujoco --no-robust >/dev/null 2>"$tmp/w.err"; rc=$?
check "read-only storage: validate exits 4 saying it is read-only" "[ $rc -eq 4 ] && grep -q 'read-only' '$tmp/w.err'"
"$JS" run "$tmp/tiny.json" --db "$tmp/ro1/new.db" >/dev/null 2>"$tmp/w.err"; rc=$?
check "read-only storage: a new database cannot be created there (exit 4)" "[ $rc -eq 4 ] && grep -q 'cannot create .*not writable' '$tmp/w.err'"

# 2. Read-only storage with a -wal of pending changes and its -shm (a writer
# stopped without a checkpoint): read with them, not without.
wal_writer() {  # wal_writer DB: commits a sweep row and leaves it in the -wal
  python3 - "$1" <<'PY'
import os, sqlite3, sys
c = sqlite3.connect(sys.argv[1], isolation_level=None)
c.execute("pragma wal_autocheckpoint = 0")
c.execute("insert into sweeps (name, title, path, created_at) values ('only_in_wal', '', '', 0)")
os._exit(0)  # no close: no checkpoint, -wal and -shm stay
PY
}
mkdir "$tmp/ro2"; cp "$tmp/good.db" "$tmp/ro2/"; wal_writer "$tmp/ro2/good.db"
check "fixture: pending changes in a -wal" "[ -s '$tmp/ro2/good.db-wal' ] && [ -e '$tmp/ro2/good.db-shm' ]"
make_ro "$tmp/ro2"
out=$("$JS" sql "select name from sweeps order by name" --db "$tmp/ro2/good.db" --format csv 2>&1); rc=$?
check "read-only storage with -wal and -shm: the -wal's changes are read" "[ $rc -eq 0 ] && grep -q only_in_wal <<<\"\$out\""
check "... and status works" "\"$JS\" status --db '$tmp/ro2/good.db' | grep -q 'sweep only_in_wal'"

# 3. The same without the -shm: refused (the file alone is stale), exit 4.
mkdir "$tmp/ro3"; cp "$tmp/good.db" "$tmp/ro3/"; wal_writer "$tmp/ro3/good.db"; rm "$tmp/ro3/good.db-shm"
make_ro "$tmp/ro3"
"$JS" status --db "$tmp/ro3/good.db" >/dev/null 2>"$tmp/s.err"; rc=$?
check "read-only storage, -wal without -shm: refused with exit 4, naming the -wal" "[ $rc -eq 4 ] && grep -q 'good.db-wal holds changes not yet in the database file' '$tmp/s.err'"

# 4. Writable storage: read commands leave no -wal and -shm behind.
mkdir "$tmp/rw"; cp "$tmp/good.db" "$tmp/rw/"
left=""
while read -r name rc; do
  no_journal_files "$tmp/rw/good.db" || left="$left $name"
  rm -f "$tmp/rw/good.db-wal" "$tmp/rw/good.db-shm"
done < <(reads "$tmp/rw/good.db")
check "writable storage: no read command leaves -wal or -shm behind" "[ -z '$left' ] || { echo \" left by:$left\"; false; }"

# 5. ... but a writer's -wal and -shm stay while it has them open, and the
# writer goes on.
python3 - "$tmp/rw/good.db" "$JS" <<'PY' >"$tmp/py.out" 2>&1; rc=$?
import os, sqlite3, subprocess, sys
db, js = sys.argv[1], sys.argv[2]
c = sqlite3.connect(db, isolation_level=None)
c.execute("insert into sweeps (name, title, path, created_at) values ('writer', '', '', 0)")
subprocess.run([js, "status", "--db", db], check=True, stdout=subprocess.DEVNULL)
assert os.path.exists(db + "-wal") and os.path.exists(db + "-shm"), "the writer's -wal or -shm was removed"
c.execute("insert into sweeps (name, title, path, created_at) values ('writer2', '', '', 0)")
assert c.execute("pragma integrity_check").fetchone()[0] == "ok"
c.close()
print("writer ok")
PY
check "a writer's -wal and -shm are left alone, and it goes on" "[ $rc -eq 0 ] && grep -q 'writer ok' '$tmp/py.out' && [ \$(sqlite3 '$tmp/rw/good.db' \"select count(*) from sweeps where name like 'writer%'\") -eq 2 ]"
exit $fail
