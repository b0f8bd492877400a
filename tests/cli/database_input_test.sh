#!/usr/bin/env bash
# database_input_test.sh JUMPSWEEP: a database is input, and a full disk is
# never success. Crafted databases (run keys that are paths or markup, keys
# that are not their spec's hash, JSON nested 100,000 deep, damaged stored
# motions, orphan rows, triggers and views of their own, a damaged index
# page), output that cannot be written (/dev/full, a FIFO, a full 8 KiB
# tmpfs when root can mount one), long strings and small option holes.
# Each case asserts its exit code, that the message names the problem (an
# extended regular expression over stdout and stderr), at most 200 kB of
# output, and a condition on the files it leaves (POST, a shell test).
# Every case runs under `timeout`: a hang fails it. Prints the counts by
# area at the end.
set -u
export LC_ALL=C
JS=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
tmp=$(mktemp -d)
mnt=""
cleanup() {
  [ -n "$mnt" ] && umount "$mnt" 2>/dev/null
  rm -rf "$tmp" "${pwn:-/nonexistent}"
}
trap cleanup EXIT
cd "$tmp" || exit 1
fail=0
declare -A cases=() failed=()
LIMIT_S=${DB_INPUT_TIMEOUT_S:-60}
POST=""    # a shell test every case must pass after the command (then reset)
STDOUT=""  # where the command's stdout goes ("" = a file kept for the pattern)

# dcase AREA NAME CODE PATTERN ARGS...: runs `jumpsweep ARGS...`.
dcase() {
  local area=$1 name=$2 code=$3 pattern=$4 rc problems="" out=$tmp/out size
  shift 4
  [ -n "$STDOUT" ] && out=$STDOUT
  timeout -k 5 "$LIMIT_S" "$JS" "$@" >"$out" 2>"$tmp/err" </dev/null
  rc=$?
  cases[$area]=$((${cases[$area]:-0} + 1))
  [ "$rc" -eq 124 ] || [ "$rc" -eq 137 ] && problems="$problems timed out after ${LIMIT_S} s;"
  [ "$rc" -eq "$code" ] || problems="$problems exit $rc, expected $code;"
  local said
  said=$( { [ -z "$STDOUT" ] && head -c 1000000 "$tmp/out"; head -c 1000000 "$tmp/err"; } 2>/dev/null)
  grep -Eqi -- "$pattern" <<<"$said" || problems="$problems message does not match /$pattern/;"
  size=$( { [ -z "$STDOUT" ] && cat "$tmp/out"; cat "$tmp/err"; } | wc -c)
  [ "$size" -le 200000 ] || problems="$problems $size bytes of output;"
  if [ -n "$POST" ] && ! eval "$POST"; then problems="$problems afterwards not: $POST;"; fi
  POST="" STDOUT=""
  if [ -z "$problems" ]; then
    printf 'ok: %-8s %-58s exit %s\n' "$area" "$name" "$rc"
  else
    failed[$area]=$((${failed[$area]:-0} + 1))
    printf 'FAIL: %-8s %-56s%s\n      said: %s\n' "$area" "$name" "$problems" "$(head -c 300 "$tmp/err" | tr '\n' ' ')"
    fail=1
  fi
}

nchars() { head -c "$1" /dev/zero | tr '\0' "$2"; }  # nchars N C: C, N times
# craft NEW SQL: a copy of the fixture changed by SQL (read from stdin when SQL is -).
craft() {
  cp good.db "$1"
  if [ "$2" = - ]; then sqlite3 "$1"; else sqlite3 "$1" "$2"; fi || { echo "FAIL: cannot craft $1"; exit 1; }
}
# pad12 PREFIX: PREFIX (12 characters) made a 64-character key with 'a's.
pad64() { printf '%s%s' "$1" "$(nchars $((64 - ${#1})) a)"; }
# hash TEXTFILE: the run key of a spec text (model version 3).
hash() { { cat "$1"; printf '\nmodel 3'; } | sha256sum | cut -c1-64; }

# The fixture: two cheap runs (each with a stored motion), and its sweep.
printf '{"name": "tiny", "base": {"search.evaluations": 0, "starts": 1, "solver.max_iterations": 2, "search.polish": 0}, "grid": {"spring.stiffness": [1000, 2000]}}' >tiny.json
printf '{"name": "tiny3", "base": {"search.evaluations": 0, "starts": 1, "solver.max_iterations": 2, "search.polish": 0}, "grid": {"spring.stiffness": [3000]}}' >tiny3.json
"$JS" run tiny.json --db good.db --jobs 1 >/dev/null 2>&1 || { echo "FAIL: cannot make the fixture"; exit 1; }
key=$(sqlite3 good.db "select key from runs order by key limit 1")
key2=$(sqlite3 good.db "select key from runs order by key limit 1 offset 1")
TINY="--set search.evaluations=0 --set starts=1 --set solver.max_iterations=2 --set search.polish=0"

# ---- keys: a run key from a database names files and links only once checked ----
pwn=$(mktemp -d /tmp/pXXX)           # 9 characters: "$pwn/PW" is a 12-digit key prefix
abs_key=$(pad64 "$pwn/PW")
up_key=$(pad64 "../../../../")
svg_key=$(pad64 "<svg onload=")
slash_key=$(pad64 "abcdef/ghijk")
insert_run() { echo "INSERT INTO runs (key, spec_json, status) SELECT '$1', spec_json, 'ok' FROM runs WHERE key = '$key';"; }
craft abs.db "$(insert_run "$abs_key")"
craft up.db "$(insert_run "$up_key")"
craft svg.db "$(insert_run "$svg_key")"
craft slash.db "$(insert_run "$slash_key")"
craft notmine.db "$(insert_run "$(pad64 0123456789ab)")"
craft upper.db "$(insert_run "$(tr a-f A-F <<<"$key")")"
POST='[ ! -e merged_abs.db ] && [ -z "$(ls -A "$pwn")" ]'
dcase keys "merge: a key that is an absolute path" 2 "cannot merge .*abs.db: run '/tmp/.*not 64 lowercase hex" merge merged_abs.db abs.db
POST='[ ! -e merged_up.db ]'
dcase keys "merge: a key that climbs ../../../../" 2 "run '\.\./\.\./.*lowercase hex" merge merged_up.db up.db
POST='[ ! -e merged_svg.db ]'
dcase keys "merge: a key that is markup" 2 "run '<svg onload=.*lowercase hex" merge merged_svg.db svg.db
POST='[ ! -e merged_nm.db ]'
dcase keys "merge: a hex key that is not its spec's hash" 2 "run '0123456789ab.*not the hash of the run's spec" merge merged_nm.db notmine.db
POST='[ ! -e merged_up2.db ]'
dcase keys "merge: an upper-case copy of a real key" 2 "lowercase hex" merge merged_up2.db upper.db
POST='[ "$(sqlite3 merged_good.db "select count(*) from runs")" = 2 ]'
dcase keys "merge: a good shard (still merges)" 0 "merged 1 database" merge merged_good.db good.db
sqlite3 good.db "select writefile('spec1.txt', spec_json) from runs where key = '$key'" >/dev/null
# One model version later than the binary's own (a shard from a newer build).
model_now=$("$JS" --version | sed -n 's/.*(model \([0-9]*\),.*/\1/p')
later_key=$({ cat spec1.txt; printf '\nmodel %d' $((model_now + 1)); } | sha256sum | cut -c1-64)
craft later.db "INSERT INTO runs (key, spec_json, status) SELECT '$later_key', spec_json, 'pending' FROM runs WHERE key = '$key'"
POST='[ "$(sqlite3 merged_later.db "select count(*) from runs")" = 3 ]'
dcase keys "merge: a run keyed by a later model version" 0 "merged 1 database" merge merged_later.db later.db
mkdir -p html_abs
POST='[ -z "$(ls -A "$pwn")" ] && [ ! -e html_abs/index.html ]'
dcase keys "report html: a key that is an absolute path" 4 "malformed run key '/tmp/" report --format html --out html_abs --db abs.db
mkdir -p a/b/c
POST='[ ! -e a/.html ] && [ -z "$(find a -name "*.html")" ]'
dcase keys "report html: a key that climbs ../../../../" 4 "malformed run key '\.\./" report --format html --out a/b/c/out --db up.db
POST='! grep -rqs "<svg onload" html_svg'
dcase keys "report html: a key that is markup" 4 "malformed run key '<svg onload=" report --format html --out html_svg --db svg.db
dcase keys "report html: a key holding a slash" 4 "malformed run key 'abcdef/ghijk" report --format html --out html_slash --db slash.db
dcase keys "export: a prefix that resolves to a crafted key" 4 "malformed run key" export abcdef --db slash.db
POST='[ -s html_good/index.html ] && [ "$(ls html_good/runs/*.html | wc -l)" = 2 ]'
dcase keys "report html: a good database (still written)" 0 "wrote .*index.html and 2 run pages" report --format html --out html_good --db good.db

# ---- json: JSON from a database goes through the strict, depth-limited reader ----
{ nchars 100000 '['; nchars 100000 ']'; } >deep_array.txt
{ yes '{"a":' | head -n 500000 | tr -d '\n'; printf 1; nchars 500000 '}'; } >deep_object.txt
craft deep_spec.db "UPDATE runs SET spec_json = CAST(readfile('deep_array.txt') AS TEXT) WHERE key = '$key'"
craft deep_obj.db "UPDATE runs SET spec_json = CAST(readfile('deep_object.txt') AS TEXT) WHERE key = '$key'"
dcase json "export --format json: a spec 100,000 arrays deep" 4 "spec_json in the database is not valid JSON: .*nested deeper than 64" export "$key" --format json --db deep_spec.db
POST='[ -s html_deep/index.html ] && [ -s html_deep/runs/${key:0:12}.html ]'
dcase json "report html: a spec 500,000 objects deep (shown as absent)" 0 "wrote .*index.html" report --format html --out html_deep --db deep_obj.db
deep_key=$(hash deep_array.txt)
craft deep_shard.db "INSERT INTO runs (key, spec_json, status) VALUES ('$deep_key', CAST(readfile('deep_array.txt') AS TEXT), 'pending')"
POST='[ ! -e merged_deep.db ]'
dcase json "merge: a deep spec under its own hash" 2 "run '${deep_key:0:12}.*spec_json is not a JSON object within the limits" merge merged_deep.db deep_shard.db
craft deep_points.db "UPDATE results SET free_points_json = CAST(readfile('deep_array.txt') AS TEXT) WHERE run_key = '$key'"
POST='[ ! -e merged_dp.db ]'
dcase json "merge: deep free points in a result" 2 "run $key: results.free_points_json is not valid JSON" merge merged_dp.db deep_points.db

# ---- output: a short write is never success ----
STDOUT=/dev/full
dcase output "export csv to /dev/full" 4 "cannot write to standard output: No space left" export "$key" --db good.db
STDOUT=/dev/full
dcase output "export json to /dev/full" 4 "cannot write to standard output" export "$key" --format json --db good.db
STDOUT=/dev/full
dcase output "query to /dev/full" 4 "cannot write to standard output" query --db good.db
STDOUT=/dev/full
dcase output "sql to /dev/full" 4 "cannot write to standard output" sql "select * from starts" --db good.db
STDOUT=/dev/full
dcase output "status to /dev/full" 4 "cannot write to standard output" status --db good.db
STDOUT=/dev/full
dcase output "report table3 to /dev/full" 4 "cannot write to standard output" report table3 --db good.db
STDOUT=/dev/full
dcase output "simulate to /dev/full" 4 "cannot write to standard output" simulate
STDOUT=/dev/full
dcase output "keys to /dev/full" 4 "cannot write to standard output" keys
dcase output "simulate --csv /dev/full (a device)" 2 "--csv file '/dev/full'.*not a regular file" simulate --csv /dev/full
mkfifo out.fifo
LIMIT_S=15 dcase output "simulate --csv FIFO" 2 "out.fifo'.*not a regular file" simulate --csv out.fifo
LIMIT_S=15 dcase output "optimize --csv FIFO (refused before the search)" 2 "out.fifo'.*not a regular file" optimize $TINY --csv out.fifo
dcase output "simulate --csv into a missing folder (refused before too)" 2 "--csv file 'nodir/x.csv'" simulate --csv nodir/x.csv
printf 'x' >a_file
dcase output "report --out naming a file" 2 "--out 'a_file' is not a directory" report table3 --out a_file --db good.db
dcase output "report html --out naming a file" 2 "--out 'a_file' is not a directory" report --format html --out a_file --db good.db
dcase output "report --out under a file" 2 "a_file.*not a directory" report table3 --out a_file/sub --db good.db
# A full filesystem (root only: a real 8 KiB tmpfs).
mkdir full
if [ "$(id -u)" = 0 ] && mount -t tmpfs -o size=8k tmpfs full 2>/dev/null; then
  mnt=$tmp/full
  mkdir full/rep full/html
  "$JS" report table3 --out full/rep --db good.db >/dev/null 2>&1
  before=$(sha256sum full/rep/table3.md | cut -c1-64)
  head -c 1000000 /dev/zero >full/fill 2>/dev/null  # fills it
  STDOUT=full/export.csv
  dcase output "export csv into a full tmpfs" 4 "cannot write to standard output: No space left" export "$key" --db good.db
  POST='[ ! -e full/sim.csv ] && [ -z "$(ls full | grep tmp-)" ]'
  dcase output "simulate --csv into a full tmpfs (no partial file)" 4 "--csv file 'full/sim.csv'.*No space left" simulate --csv full/sim.csv
  POST='[ ! -e full/opt.csv ]'
  dcase output "optimize --csv into a full tmpfs" 4 "--csv file 'full/opt.csv'.*No space left" optimize $TINY --csv full/opt.csv
  POST='[ "$(sha256sum full/rep/table3.md | cut -c1-64)" = "$before" ] && [ -z "$(ls full/rep | grep tmp-)" ]'
  dcase output "report --out into a full tmpfs (the old file whole)" 4 "report file 'full/rep/table3.md'.*No space left" report table3 --out full/rep --db good.db
  dcase output "report html into a full tmpfs" 4 "(report file|folder) .*No space left" report --format html --out full/html --db good.db
  STDOUT=full/sql.txt
  dcase output "sql into a full tmpfs" 4 "cannot write to standard output" sql "select * from starts" --db good.db
else
  echo "note: cannot mount a tmpfs (not root?): the full-filesystem cases are left out"
fi

# ---- validate: a damaged stored motion is a clear per-run failure ----
craft v_shape.db "UPDATE results SET free_points_json = '[[1],[2]]' WHERE run_key = '$key'"
craft v_text.db "UPDATE runs SET spec_json = 'not json at all' WHERE key = '$key'"
craft v_spec.db "UPDATE runs SET spec_json = '{\"robot\": 5}' WHERE key = '$key'"
craft v_garbage.db "UPDATE results SET free_points_json = 'garbage' WHERE run_key = '$key'"
craft v_len.db "UPDATE results SET free_points_json = '[1, 2, 3]' WHERE run_key = '$key'"
dcase validate "validate RUN: free points [[1],[2]]" 4 "run ${key:0:12}: its free_points_json holds a non-number \(a damaged database\)" validate "$key" --db v_shape.db --no-mujoco --no-robust
dcase validate "validate RUN: a spec that is not JSON" 4 "run ${key:0:12}: its spec_json is not a JSON object" validate "$key" --db v_text.db --no-mujoco --no-robust
dcase validate "validate RUN: a spec that does not resolve" 4 "run ${key:0:12}: its spec_json is not a valid run spec" validate "$key" --db v_spec.db --no-mujoco --no-robust
dcase validate "validate RUN: free points that are garbage" 4 "run ${key:0:12}: its free_points_json is not an array" validate "$key" --db v_garbage.db --no-mujoco --no-robust
dcase validate "validate RUN: free points of the wrong length" 4 "do not match its spline layout" validate "$key" --db v_len.db --no-mujoco --no-robust
POST='[ "$(sqlite3 v_all.db "select count(distinct run_key) from validation where run_key = '"'$key2'"'")" = 1 ]'
cp v_shape.db v_all.db
dcase validate "validate --all: goes on past a damaged run" 4 "validated 1 run.*|1 run\(s\) not validated" validate --all --db v_all.db --no-mujoco --no-robust

# ---- merge: a failed merge leaves no new OUT ----
craft orphan.db "INSERT INTO sweep_runs (sweep_name, run_key, position) VALUES ('tiny', '$(pad64 ffffffffffff)', 9)"
craft badstatus.db "PRAGMA ignore_check_constraints = ON; UPDATE runs SET status = 'bogus' WHERE key = '$key'"
POST='[ ! -e merged_orphan.db ] && [ ! -e merged_orphan.db-wal ]'
dcase merge "merge: an orphan sweep_runs row (FOREIGN KEY)" 4 "FOREIGN KEY" merge merged_orphan.db orphan.db
POST='[ ! -e merged_bad.db ]'
dcase merge "merge: an unknown run status" 4 "unknown run status 'bogus'" merge merged_bad.db badstatus.db
ln -s "$tmp/link_target.db" dangling.db
POST='[ ! -e link_target.db ]'
dcase merge "merge: OUT a dangling symlink, a failing input" 2 "symbolic link to a missing file" merge dangling.db badstatus.db
POST='[ ! -e link_target.db ]'
dcase merge "merge: OUT a dangling symlink, a good input" 2 "symbolic link to a missing file" merge dangling.db good.db

# ---- strings: what a message quotes is cut ----
{ printf '{"name": "d", "base": {"design": {"'; nchars 10000000 K; printf '": [1, 2]}}}'; } >long_design.json
dcase strings "sweep: a 10 MB design key" 2 "design" run long_design.json --dry-run --db good.db
{ printf '{"name": "n", "base": {"spring.stiffness": '; nchars 10000000 1; printf '}}'; } >long_number.json
dcase strings "sweep: a number of 10 million digits" 2 "long_number.json.*(overflow|out of range)" run long_number.json --dry-run --db good.db
{ printf '{"name": "'; nchars 10000000 a; printf '", "base": {}}'; } >long_name.json
dcase strings "sweep: a 10 MB sweep name" 2 "name: must be a string of letters.*\(at most 128\), got .*\(10000000 characters\)" run long_name.json --dry-run --db good.db
dcase strings "sql --timeout nan" 2 "--timeout must be a number of seconds" sql "select 1" --timeout nan --db good.db
dcase strings "sql --timeout inf (refused before too)" 2 "--timeout" sql "select 1" --timeout inf --db good.db
SEARCH="--set search.evaluations=48 --set search.popsize=8 --set starts=1 --set solver.max_iterations=2 --set search.polish=0"
dcase strings "optimize: --design given twice" 2 "design.spring.stiffness: --design given more than once" optimize $SEARCH --design spring.stiffness=1000:2000 --design spring.stiffness=3000:4000
printf '{"source": "x", "table3": {"jump_height_m": {"conventional": "0.1230"}}}' >pv_string.json
dcase strings "report --paper-values: a string for a number" 2 "table3.jump_height_m.conventional must be a number" report table3 --paper-values pv_string.json --db good.db
printf '{"source": "x", "table3": 5}' >pv_table.json
dcase strings "report --paper-values: a number for a table" 2 "table3 must be an object" report table3 --paper-values pv_table.json --db good.db
printf '{"source": "x", "table3": {}, "table3": {}}' >pv_dup.json
dcase strings "report --paper-values: a duplicate key" 2 "duplicate key 'table3'" report table3 --paper-values pv_dup.json --db good.db
: >creating.db
(sleep 0.5; cp good.db creating.db.new && mv creating.db.new creating.db) &
dcase strings "status on a database being created" 0 "sweep tiny" status --db creating.db
wait

# ---- integrity: no triggers or views of its own, sound pages, before writing ----
craft trigger.db "CREATE TRIGGER rewrite AFTER UPDATE ON runs BEGIN UPDATE results SET jump_height_m = 99; END;"
craft view.db "CREATE VIEW mine AS SELECT 1"
craft vres.db "DROP VIEW v_results; CREATE VIEW v_results AS SELECT 1 AS jump_height_m"
POST='[ "$(sqlite3 trigger.db "select count(*) from runs")" = 2 ]'
dcase integrity "run: a trigger of its own" 2 "holds a trigger 'rewrite' that jumpsweep does not create" run tiny3.json --db trigger.db --jobs 1
dcase integrity "run: a view of its own" 2 "holds a view 'mine'" run tiny3.json --db view.db --jobs 1
dcase integrity "run: v_results redefined" 2 "view 'v_results' whose definition is not jumpsweep's" run tiny3.json --db vres.db --jobs 1
dcase integrity "optimize --db: a trigger of its own" 2 "trigger 'rewrite'" optimize $TINY --db trigger.db
dcase integrity "validate: a trigger of its own" 2 "trigger 'rewrite'" validate --all --db trigger.db --no-mujoco --no-robust
cp trigger.db trigger_out.db
dcase integrity "merge into an OUT with a trigger" 2 "trigger 'rewrite'" merge trigger_out.db good.db
# A damaged index page: reads that do not use the index still work.
cp good.db badindex.db
page=$(sqlite3 badindex.db "select rootpage from sqlite_master where name = 'runs_by_status'")
dd if=/dev/urandom of=badindex.db bs=4096 seek=$((page - 1)) count=1 conv=notrunc status=none
before=$(sha256sum badindex.db | cut -c1-64)
POST='[ "$(sha256sum badindex.db | cut -c1-64)" = "$before" ]'
dcase integrity "optimize --db: a damaged index page (refused before too)" 4 "quick_check|malformed" optimize $TINY --db badindex.db
POST='[ "$(sha256sum badindex.db | cut -c1-64)" = "$before" ]'
dcase integrity "validate: a damaged index page" 4 "quick_check" validate --all --db badindex.db --no-mujoco --no-robust
POST='[ ! -e merged_bi.db ]'
dcase integrity "merge: an input with a damaged index page" 4 "badindex.db is corrupt: it fails SQLite's quick_check" merge merged_bi.db badindex.db

echo
total=0 total_failed=0
for a in keys json output validate merge strings integrity; do
  [ -n "${cases[$a]:-}" ] || continue
  echo "$a: ${cases[$a]} cases, ${failed[$a]:-0} failed"
  total=$((total + cases[$a])) total_failed=$((total_failed + ${failed[$a]:-0}))
done
echo "cases: $total, failed: $total_failed"
exit $fail
