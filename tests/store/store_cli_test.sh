#!/usr/bin/env bash
# The database commands on real files that are not what they should be:
# every command gives the same exit code for the same kind of database
# problem (2: the file given is unusable, nothing written; 4: the database
# failed), with a message naming it.
set -u
JS="$1"
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail=0
check() { if eval "$2"; then echo "ok: $1"; else echo "FAIL: $1"; fail=1; fi; }
# run_js NAME ARGS...: runs jumpsweep, stderr to $tmp/NAME.err, exit code in $rc.
run_js() { local name=$1; shift; timeout 60 "$JS" "$@" >"$tmp/$name.out" 2>"$tmp/$name.err"; rc=$?; }

# A small real database: two cheap runs.
printf '{"name": "tiny", "base": {"search.evaluations": 0, "starts": 1, "solver.max_iterations": 2, "search.polish": 0}, "grid": {"spring.stiffness": [1000, 2000]}}' >"$tmp/tiny.json"
"$JS" run "$tmp/tiny.json" --db "$tmp/good.db" --jobs 1 >/dev/null 2>&1
key=$(sqlite3 "$tmp/good.db" "select key from runs limit 1")
check "the fixture database has 2 runs" "[ \$(sqlite3 '$tmp/good.db' 'select count(*) from runs') -eq 2 ]"

# Each read command, then the writing ones, on database file $1.
read_commands() {
  run_js status status --db "$1"; echo "status $rc"
  run_js query query --db "$1"; echo "query $rc"
  run_js export export "$key" --db "$1"; echo "export $rc"
  run_js report report table3 --db "$1"; echo "report $rc"
  run_js sql sql "select count(*) from runs" --db "$1"; echo "sql $rc"
  run_js dry run "$tmp/tiny.json" --dry-run --db "$1"; echo "dry-run $rc"
}
write_commands() {
  run_js run run "$tmp/tiny.json" --db "$1" --jobs 1; echo "run $rc"
  run_js merge merge "$tmp/merged_$2.db" "$1"; echo "merge $rc"
  run_js validate validate "$key" --db "$1" --no-mujoco --no-robust; echo "validate $rc"
}
# every_exit CODE PATTERN FILE TAG [SKIP]: every command (but SKIP) exits
# CODE and says PATTERN.
every_exit() {
  local code=$1 pattern=$2 file=$3 tag=$4 skip=${5:-} bad=""
  while read -r cmd c; do
    [ "$cmd" = "$skip" ] && continue
    if [ "$c" != "$code" ] || ! grep -Eqi -- "$pattern" "$tmp/${cmd/dry-run/dry}.err"; then
      bad="$bad $cmd=$c($(head -c 200 "$tmp/${cmd/dry-run/dry}.err" | tr '\n' ' '))"
    fi
  done < <(read_commands "$file"; write_commands "$file" "$tag")
  [ -z "$bad" ] || echo "  $tag:$bad"
  [ -z "$bad" ]
}

# Not an SQLite file at all: bad input (2), and the file is left as it was.
printf 'this is a text file, not a database\n%.0s' {1..200} >"$tmp/text.db"
sum=$(md5sum <"$tmp/text.db")
check "a text file: every command exits 2 naming it" "every_exit 2 'not an SQLite database' '$tmp/text.db' text"
check "a text file is left byte-identical" "[ \"\$(md5sum <'$tmp/text.db')\" = \"$sum\" ]"

# A directory and a FIFO as --db: bad input, no hang.
mkdir "$tmp/dir.db"
check "a directory: every command exits 2 naming it" "every_exit 2 'is a directory|merge .*not a regular file' '$tmp/dir.db' dir"
mkfifo "$tmp/fifo.db"
check "a FIFO: every command exits 2 (none hangs)" "every_exit 2 'not a regular file' '$tmp/fifo.db' fifo"

# A newer schema: bad input (2) for every command, nothing written.
cp "$tmp/good.db" "$tmp/newer.db"
sqlite3 "$tmp/newer.db" "pragma user_version = 99"
sum=$(md5sum <"$tmp/newer.db")
check "a newer schema: every command exits 2 naming it" "every_exit 2 'is newer than this jumpsweep|schema version is 99, this' '$tmp/newer.db' newer"
check "a newer schema is left byte-identical" "[ \"\$(md5sum <'$tmp/newer.db')\" = \"$sum\" ]"

# The same in rollback-journal mode: the writing commands used to switch
# it to WAL (rewriting its header) before refusing it.
cp "$tmp/good.db" "$tmp/newer_rj.db"
sqlite3 "$tmp/newer_rj.db" "pragma journal_mode = delete; pragma user_version = 99" >/dev/null
sum=$(md5sum <"$tmp/newer_rj.db")
check "a newer rollback-journal database: every command exits 2" "every_exit 2 'is newer than this jumpsweep|schema version is 99, this' '$tmp/newer_rj.db' newer_rj"
run_js opt optimize --set starts=1 --set search.evaluations=0 --set solver.max_iterations=1 --db "$tmp/newer_rj.db"
check "optimize --db on it exits 2 too" "[ $rc -eq 2 ] && grep -q 'is newer than this jumpsweep' '$tmp/opt.err'"
check "it is left byte-identical, still in rollback-journal mode, no -wal" "[ \"\$(md5sum <'$tmp/newer_rj.db')\" = \"$sum\" ] && [ ! -e '$tmp/newer_rj.db-wal' ] && [ \"\$(sqlite3 '$tmp/newer_rj.db' 'pragma journal_mode')\" = delete ]"

# Another program's SQLite database: not ours, bad input, left as it was
# (a run used to add jumpsweep's tables to it and switch it to WAL).
sqlite3 "$tmp/other.db" "create table bookmarks (url text); insert into bookmarks values ('https://example.org')"
sum=$(md5sum <"$tmp/other.db")
run_js other run "$tmp/tiny.json" --db "$tmp/other.db" --jobs 1
check "another program's database: run exits 2 naming it" "[ $rc -eq 2 ] && grep -q 'is not a jumpsweep database' '$tmp/other.err'"
run_js other_sql sql "select count(*) from bookmarks" --db "$tmp/other.db"
check "... so does sql" "[ $rc -eq 2 ] && grep -q 'is not a jumpsweep database' '$tmp/other_sql.err'"
check "... and it is left byte-identical" "[ \"\$(md5sum <'$tmp/other.db')\" = \"$sum\" ] && [ ! -e '$tmp/other.db-wal' ]"

# A corrupt database (its pages after the schema overwritten): a database
# error (4) for every command.
cp "$tmp/good.db" "$tmp/corrupt.db"
pages=$(( $(stat -c %s "$tmp/corrupt.db") / 4096 ))
head -c $(( (pages - 1) * 4096 )) /dev/urandom | dd of="$tmp/corrupt.db" bs=4096 seek=1 conv=notrunc status=none
check "a corrupt database: every command exits 4 naming it" "every_exit 4 'database error: .*malformed' '$tmp/corrupt.db' corrupt"

# Only the time series' root page corrupt (the schema reads fine): the
# statements that read it fail as a database error too.
cp "$tmp/good.db" "$tmp/corrupt2.db"
root=$(sqlite3 "$tmp/corrupt2.db" "select rootpage from sqlite_master where name = 'samples'")
head -c 4096 /dev/urandom | dd of="$tmp/corrupt2.db" bs=4096 seek=$((root - 1)) conv=notrunc status=none
run_js sql2 sql "select count(*) from samples" --db "$tmp/corrupt2.db"
check "sql on a corrupt table exits 4 (not 2: the statement is fine)" "[ $rc -eq 4 ] && grep -q 'database error: .*malformed' '$tmp/sql2.err'"
run_js export2 export "$key" --db "$tmp/corrupt2.db"
check "export of a corrupt table exits 4" "[ $rc -eq 4 ] && grep -q 'database error: .*malformed' '$tmp/export2.err'"

# sql's resource limits: a statement that never ends, or whose result would
# not fit in memory, is stopped with exit 2 and a message naming the limit.
forever="WITH RECURSIVE c(x) AS (SELECT 1 UNION ALL SELECT x + 1 FROM c)"
limit_hit() {  # limit_hit NAME PATTERN MAX_SECONDS SQL [OPTIONS]: exit 2 naming it, in time
  local name=$1 pattern=$2 max=$3 sql=$4; shift 4
  local t0=$SECONDS
  timeout 60 "$JS" sql "$sql" --db "$tmp/good.db" "$@" >"$tmp/$name.out" 2>"$tmp/$name.err"; rc=$?
  local took=$((SECONDS - t0))
  echo "  $name: exit $rc after ${took} s: $(head -c 160 "$tmp/$name.err")"
  [ $rc -eq 2 ] && grep -q -- "$pattern" "$tmp/$name.err" && [ ! -s "$tmp/$name.out" ] && [ $took -le $max ]
}
check "sql: a recursive CTE that never ends is stopped at --timeout" "limit_hit never 'ran past the time limit of 1 s (--timeout)' 10 \"$forever SELECT count(*) FROM c\" --timeout 1"
check "sql: endless rows stop at the default --max-rows (1000000)" "limit_hit rows 'more than 1000000 rows (--max-rows)' 30 \"$forever SELECT x FROM c\""
check "sql: a huge result stops at the default --max-bytes (256 MiB)" "limit_hit bytes 'larger than 268435456 bytes (--max-bytes)' 30 \"$forever SELECT randomblob(1000000) FROM c\""
check "sql: one huge value is refused (SQLITE_LIMIT_LENGTH)" "limit_hit value 'a value may be at most 268435456 bytes' 10 'SELECT zeroblob(1000000000)'"
check "sql: a statement needing too much memory is stopped" "limit_hit heap 'more memory than jumpsweep sql allows SQLite (65 MiB' 30 \"WITH RECURSIVE c(x) AS (SELECT 1 UNION ALL SELECT x + 1 FROM c LIMIT 250000) SELECT count(DISTINCT randomblob(400)) FROM c\" --max-bytes 1048576"
run_js sqlok sql "$forever SELECT x FROM c LIMIT 3" --db "$tmp/good.db" --format csv --max-rows 3
check "sql: within the limits, as usual" "[ $rc -eq 0 ] && [ \"\$(tr '\n' ' ' <'$tmp/sqlok.out')\" = 'x 1 2 3 ' ]"
run_js sqlbad sql "select 1" --db "$tmp/good.db" --timeout 0
check "sql: --timeout 0 is bad input" "[ $rc -eq 2 ]"

exit $fail
