#!/usr/bin/env bash
# hostile_input_test.sh JUMPSWEEP: a corpus of hostile input, generated here
# (sweep files, command lines, query filters, sql statements, database
# files). Each case asserts its exit code (2: bad input, 4: the database
# failed, 0 where the input is odd but valid), that the message names the
# problem (an extended regular expression), and that the database file
# given is left as it was (sha256 and no new -wal/-shm; absent if it was
# absent; a FIFO, directory or device unchanged). Every case runs under
# `timeout`: a hang fails it. Prints the counts at the end.
set -u
export LC_ALL=C
JS=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
cd "$tmp" || exit 1
fail=0 cases=0
declare -A by_code=()
LIMIT_S=${HOSTILE_TIMEOUT_S:-60}

# fingerprint PATH: what must not change.
fingerprint() {
  local p=$1 f
  if [ ! -e "$p" ] && [ ! -L "$p" ]; then
    f="absent"
  elif [ -f "$p" ]; then
    f="file $(sha256sum <"$p" | cut -c1-64)"
  else
    f="$(stat -c '%F %i %s %Y' "$p")"
  fi
  for ext in -wal -shm -journal; do [ -e "$p$ext" ] && f="$f +$ext"; done
  echo "$f"
}

# hcase NAME CODE PATTERN DB ARGS...: runs `jumpsweep ARGS...`; DB is the
# database file the command is given (or would default to), checked unchanged.
hcase() {
  local name=$1 code=$2 pattern=$3 db=$4 before after rc t0 t1 problems=""
  shift 4
  before=$(fingerprint "$db")
  t0=$(date +%s.%N)
  timeout -k 5 "$LIMIT_S" "$JS" "$@" >"$tmp/out" 2>"$tmp/err" </dev/null
  rc=$?
  t1=$(date +%s.%N)
  after=$(fingerprint "$db")
  cases=$((cases + 1))
  by_code[$rc]=$((${by_code[$rc]:-0} + 1))
  [ "$rc" -eq 124 ] || [ "$rc" -eq 137 ] && problems="$problems timed out after ${LIMIT_S} s;"
  [ "$rc" -eq "$code" ] || problems="$problems exit $rc, expected $code;"
  head -c 1000000 "$tmp/out" "$tmp/err" 2>/dev/null | grep -Eqi -- "$pattern" ||
    problems="$problems message does not match /$pattern/;"
  [ "$before" = "$after" ] || problems="$problems database changed ($before -> $after);"
  local size
  size=$(cat "$tmp/out" "$tmp/err" | wc -c)
  [ "$size" -le 200000 ] || problems="$problems $size bytes of output;"
  if [ -z "$problems" ]; then
    printf 'ok: %-40s exit %s  %.2f s\n' "$name" "$rc" "$(echo "$t1 - $t0" | bc)"
  else
    printf 'FAIL: %-38s%s\n      said: %s\n' "$name" "$problems" "$(head -c 300 "$tmp/err" | tr '\n' ' ')"
    fail=1
  fi
}

# A small real database (two cheap runs), and a copy every case may see.
printf '{"name": "tiny", "base": {"search.evaluations": 0, "starts": 1, "solver.max_iterations": 2, "search.polish": 0}, "grid": {"spring.stiffness": [1000, 2000]}}' >tiny.json
"$JS" run tiny.json --db good.db --jobs 1 >/dev/null 2>&1 || { echo "FAIL: cannot make the fixture"; exit 1; }
DB=$tmp/good.db
key=$(sqlite3 "$DB" "select key from runs limit 1")
sweep() { printf '%s' "$2" >"$1"; }  # sweep FILE TEXT

# ---- sweep files (run FILE --db good.db: a bad file writes nothing) ----
sweep nan.json '{"name": "n", "base": {"spring.stiffness": NaN}}'
hcase "sweep: NaN" 2 "nan.json.*(syntax error|invalid literal)" "$DB" run nan.json --db "$DB"
sweep inf.json '{"name": "n", "base": {"spring.stiffness": Infinity}}'
hcase "sweep: Infinity" 2 "inf.json.*(syntax error|invalid literal)" "$DB" run inf.json --db "$DB"
sweep minf.json '{"name": "n", "grid": {"spring.stiffness": [1000, -Infinity]}}'
hcase "sweep: -Infinity" 2 "minf.json.*(syntax error|invalid)" "$DB" run minf.json --db "$DB"
sweep big.json '{"name": "n", "base": {"spring.stiffness": 1e400}}'
hcase "sweep: 1e400" 2 "big.json.*(1e400|out of range|overflow)" "$DB" run big.json --db "$DB"
sweep mbig.json '{"name": "n", "base": {"t_final": -1e400}}'
hcase "sweep: -1e400" 2 "mbig.json.*(1e400|out of range|overflow)" "$DB" run mbig.json --db "$DB"
sweep tiny_num.json '{"name": "n", "base": {"dt": 1e-400}}'
hcase "sweep: 1e-400 (underflows to 0)" 2 "base.dt: out of range" "$DB" run tiny_num.json --db "$DB"
sweep dup.json '{"name": "n", "base": {"robot": "biarticular", "robot": "conventional"}}'
hcase "sweep: duplicate key in base" 2 "base: duplicate key 'robot'" "$DB" run dup.json --db "$DB"
sweep dup2.json '{"name": "n", "name": "m", "base": {}}'
hcase "sweep: duplicate top-level key" 2 "duplicate key 'name'" "$DB" run dup2.json --db "$DB"
sweep dup3.json '{"name": "n", "base": {"masses": {"trunk": 10, "trunk": 11}}}'
hcase "sweep: duplicate nested key" 2 "base.masses: duplicate key 'trunk'" "$DB" run dup3.json --db "$DB"
printf '\xef\xbb\xbf{"name": "bom", "base": {"starts": 1}}' >bom.json
hcase "sweep: UTF-8 BOM (ignored, valid)" 0 "1 unique runs" "$DB" run bom.json --dry-run --db "$DB"
printf '{"name": "bom", \xef\xbb\xbf"base": {}}' >bom_mid.json
hcase "sweep: BOM inside the text" 2 "bom_mid.json.*(syntax error|invalid)" "$DB" run bom_mid.json --db "$DB"
printf '\xfe\xff\x00{' >bom16.json
hcase "sweep: UTF-16 BOM" 2 "bom16.json.*(syntax error|invalid)" "$DB" run bom16.json --db "$DB"
printf '{"name": "n\xff\xfe", "base": {}}' >utf8.json
hcase "sweep: invalid UTF-8 in a string" 2 "utf8.json.*(invalid|UTF-8)" "$DB" run utf8.json --db "$DB"
printf '{"name": "n", "base": {"robot": "bi\xc3"}}' >utf8b.json
hcase "sweep: truncated UTF-8 sequence" 2 "utf8b.json.*(invalid|UTF-8)" "$DB" run utf8b.json --db "$DB"
printf '{"name": "n", \xc0\xaf "base": {}}' >utf8c.json
hcase "sweep: invalid UTF-8 outside strings" 2 "utf8c.json.*(syntax error|invalid)" "$DB" run utf8c.json --db "$DB"
printf '{"name": "n", "base": {"robot": "bi\x00articular"}}' >nul.json
hcase "sweep: NUL byte in a string" 2 "nul.json.*(syntax error|invalid|control)" "$DB" run nul.json --db "$DB"
sweep trunc.json '{"name": "n", "grid": {"spring.stiffness": [1000, 20'
hcase "sweep: truncated" 2 "trunc.json.*(syntax error|unexpected end)" "$DB" run trunc.json --db "$DB"
sweep trunc2.json '{"name": "n", "base": {"robot": "biartic'
hcase "sweep: truncated in a string" 2 "trunc2.json.*(syntax error|unexpected end|missing closing quote)" "$DB" run trunc2.json --db "$DB"
: >empty.json
hcase "sweep: empty file" 2 "empty.json.*(syntax error|unexpected end|empty)" "$DB" run empty.json --db "$DB"
sweep garbage.json '{"name": "n", "base": {}} {"name": "m"}'
hcase "sweep: trailing garbage" 2 "garbage.json.*(syntax error|expected end)" "$DB" run garbage.json --db "$DB"
sweep comment.json '{"name": "n", /* comment */ "base": {}}'
hcase "sweep: a comment" 2 "comment.json.*(syntax error|invalid)" "$DB" run comment.json --db "$DB"
nchars() { head -c "$1" /dev/zero | tr '\0' "$2"; }  # nchars N C: C, N times
{ printf '{"name": "d", "base": {"q_start": '; nchars 70000 '['; printf 1; nchars 70000 ']'; printf '}}'; } >deep.json
hcase "sweep: arrays 70,000 deep" 2 "nested deeper than 64 levels" "$DB" run deep.json --db "$DB"
{ printf '{"name": "d", "base": '; yes '{"a": ' | head -n 70000 | tr -d '\n'; printf 1; nchars 70000 '}'; printf '}'; } >deep_obj.json
hcase "sweep: objects 70,000 deep" 2 "nested deeper than 64 levels" "$DB" run deep_obj.json --db "$DB"
nchars 70000 '[' >deep_open.json
hcase "sweep: 70,000 unclosed brackets" 2 "deep_open.json.*nested deeper than 64 levels" "$DB" run deep_open.json --db "$DB"
sweep cyc_a.json '{"name": "a", "base": {}, "include": ["cyc_b.json"]}'
sweep cyc_b.json '{"name": "b", "base": {"seed": 2}, "include": ["cyc_a.json"]}'
hcase "sweep: include cycle a -> b -> a" 2 "include cycle: .*cyc_a.json -> .*cyc_b.json -> .*cyc_a.json" "$DB" run cyc_a.json --db "$DB"
sweep self.json '{"name": "s", "include": ["./self.json"]}'
hcase "sweep: includes itself" 2 "include cycle: .*self.json -> .*self.json" "$DB" run self.json --db "$DB"
mkdir -p sub && sweep sub/up.json '{"name": "u", "include": ["../cyc_via.json"]}'
sweep cyc_via.json '{"name": "v", "base": {}, "include": ["sub/up.json"]}'
hcase "sweep: include cycle through ../" 2 "include cycle" "$DB" run cyc_via.json --db "$DB"
ln -s cyc_link_target.json cyc_link.json
sweep cyc_link_target.json '{"name": "l", "include": ["cyc_link.json"]}'
hcase "sweep: include cycle through a symlink" 2 "include cycle" "$DB" run cyc_link_target.json --db "$DB"
mkdir chain
for i in $(seq 0 4999); do
  printf '{"name": "c%d", "base": {"seed": %d}, "include": ["c%d.json"]}' "$i" "$((i + 1))" "$((i + 1))" >"chain/c$i.json"
done
printf '{"name": "c5000", "base": {"seed": 5001}}' >chain/c5000.json
hcase "sweep: include chain of 5,000 files" 2 "includes nested deeper than 64 files" "$DB" run chain/c0.json --db "$DB"
mkdir bomb
for i in $(seq 0 63); do
  n=$((i + 1))
  inc=$([ $i -lt 63 ] && printf ', "include": ["b%d.json", "./b%d.json"]' $n $n)
  printf '{"name": "b%d", "base": {"seed": %d}%s}' "$i" "$n" "$inc" >"bomb/b$i.json"
done
hcase "sweep: include bomb (64 files, each includes the next twice)" 0 "64 unique runs" "$DB" run bomb/b0.json --dry-run --db "$DB"
mkdir wide
list=""
for i in $(seq 0 1199); do
  printf '{"name": "w", "base": {"seed": %d}}' $((i + 1)) >"wide/w$i.json"
  list="$list${list:+, }\"w$i.json\""
done
printf '{"name": "wide", "include": [%s]}' "$list" >wide/top.json
hcase "sweep: 1,200 distinct included files" 2 "more than 1000 sweep files" "$DB" run wide/top.json --db "$DB" --allow-large
mkfifo fifo.json
hcase "sweep: a FIFO as the sweep file" 2 "fifo.json' is not a regular file" "$DB" run fifo.json --db "$DB"
sweep inc_fifo.json '{"name": "f", "base": {}, "include": ["fifo.json"]}'
hcase "sweep: a FIFO as an include" 2 "include\[0\]: sweep file .*fifo.json' is not a regular file" "$DB" run inc_fifo.json --db "$DB"
hcase "sweep: /dev/zero as the sweep file" 2 "/dev/zero' is not a regular file" "$DB" run /dev/zero --db "$DB"
sweep inc_zero.json '{"name": "z", "base": {}, "include": ["/dev/zero"]}'
hcase "sweep: /dev/zero as an include" 2 "include\[0\]: sweep file '/dev/zero' is not a regular file" "$DB" run inc_zero.json --db "$DB"
sweep inc_stdin.json '{"name": "z", "base": {}, "include": ["/dev/stdin"]}'
hcase "sweep: /dev/stdin as an include" 2 "not a regular file|cannot read" "$DB" run inc_stdin.json --db "$DB"
mkdir dir.json
hcase "sweep: a directory as the sweep file" 2 "dir.json' is not a regular file" "$DB" run dir.json --db "$DB"
hcase "sweep: a missing file" 2 "cannot read sweep file '.*nope.json'" "$DB" run nope.json --db "$DB"
sweep inc_missing.json '{"name": "m", "base": {}, "include": ["nope.json"]}'
hcase "sweep: a missing include" 2 "include\[0\]: cannot read sweep file" "$DB" run inc_missing.json --db "$DB"
{ printf '{"name": "h", "base": {}}'; head -c $((17 << 20)) /dev/zero | tr '\0' ' '; } >huge.json
hcase "sweep: a 17 MiB file" 2 "larger than 16 MiB" "$DB" run huge.json --db "$DB"
{ printf '{"name": "k", "base": {}, "'; nchars 10000000 k; printf '": 1}'; } >longtop.json
hcase "sweep: a 10 MB unknown top-level key" 2 "unknown key 'kkkk.*\(10000000 characters\)" "$DB" run longtop.json --db "$DB"
{ printf '{"name": "k", "base": {"'; nchars 10000000 k; printf '": 1}}'; } >longbase.json
hcase "sweep: a 10 MB unknown run key" 2 "unknown key 'kkkk.*\(10000000 characters\)" "$DB" run longbase.json --db "$DB"
{ printf '{"name": "k", "grid": {"'; nchars 10000000 k; printf '": [1]}}'; } >longgrid.json
hcase "sweep: a 10 MB unknown grid key" 2 "unknown key 'kkkk.*\(10000000 characters\)" "$DB" run longgrid.json --db "$DB"
{ printf '{"name": "k", "base": {"'; nchars 5000000 k; printf '": 1, "'; nchars 5000000 k; printf '": 2}}'; } >longdup.json
hcase "sweep: a 5 MB key twice" 2 "duplicate key 'kkkk.*\(5000000 characters\)" "$DB" run longdup.json --db "$DB"
sweep zero.json '{"name": "z", "grid": {"spring.activation_angle_deg": [0, -0, 0.0, -0.0]}, "base": {"robot": "biarticular"}}'
hcase "sweep: -0 and 0 are one run" 0 "1 unique runs" "$DB" run zero.json --dry-run --db "$DB"
sweep unknown.json '{"name": "u", "base": {"spring.stifness": 1000}}'
hcase "sweep: unknown run key" 2 "unknown key 'spring.stifness' \(did you mean 'spring.stiffness'" "$DB" run unknown.json --db "$DB"
sweep unknown_top.json '{"name": "u", "bsae": {}}'
hcase "sweep: unknown top-level key" 2 "unknown key 'bsae' \(did you mean 'base'" "$DB" run unknown_top.json --db "$DB"
sweep type1.json '{"name": "t", "base": {"spring.stiffness": "stiff"}}'
hcase "sweep: a string for a number" 2 "base.spring.stiffness" "$DB" run type1.json --db "$DB"
sweep type2.json '{"name": "t", "base": {"robot": 5}}'
hcase "sweep: a number for a string" 2 "base.robot" "$DB" run type2.json --db "$DB"
sweep type3.json '{"name": "t", "base": {"starts": 1.5}}'
hcase "sweep: a fraction for an integer" 2 "base.starts" "$DB" run type3.json --db "$DB"
sweep type4.json '{"name": "t", "base": {"starts": true}}'
hcase "sweep: a boolean for an integer" 2 "base.starts" "$DB" run type4.json --db "$DB"
sweep type5.json '{"name": "t", "base": {"robot": null}}'
hcase "sweep: null for a string" 2 "base.robot" "$DB" run type5.json --db "$DB"
sweep type6.json '{"name": "t", "base": []}'
hcase "sweep: base is an array" 2 "base: must be an object" "$DB" run type6.json --db "$DB"
sweep type7.json '{"name": "t", "grid": {"seed": 3}}'
hcase "sweep: a grid axis that is not an array" 2 "grid.seed: must be a non-empty array" "$DB" run type7.json --db "$DB"
sweep type8.json '{"name": 7, "base": {}}'
hcase "sweep: a number for the name" 2 "name: must be a string" "$DB" run type8.json --db "$DB"
sweep type9.json '[{"name": "t"}]'
hcase "sweep: an array at the top" 2 "must be a JSON object" "$DB" run type9.json --db "$DB"
sweep type10.json '"table3"'
hcase "sweep: a string at the top" 2 "must be a JSON object" "$DB" run type10.json --db "$DB"
sweep type11.json '{"name": "t", "include": "table3.json"}'
hcase "sweep: include is a string" 2 "include: must be a non-empty array" "$DB" run type11.json --db "$DB"
sweep type12.json '{"name": "t", "include": [1]}'
hcase "sweep: include of a number" 2 "include\[0\]: must be a path" "$DB" run type12.json --db "$DB"
sweep range1.json '{"name": "r", "base": {"spring.stiffness": -5}}'
hcase "sweep: negative stiffness" 2 "spring.stiffness.*out of range" "$DB" run range1.json --db "$DB"
sweep range2.json '{"name": "r", "base": {"dt": 0}}'
hcase "sweep: dt 0" 2 "base.dt: out of range" "$DB" run range2.json --db "$DB"
sweep range3.json '{"name": "r", "base": {"starts": 1000000000}}'
hcase "sweep: a billion starts" 2 "base.starts.*out of range" "$DB" run range3.json --db "$DB"
sweep range4.json '{"name": "r", "base": {"seed": -1}}'
hcase "sweep: a negative seed" 2 "base.seed" "$DB" run range4.json --db "$DB"
sweep range5.json '{"name": "r", "base": {"seed": 18446744073709551616}}'
hcase "sweep: a seed of 2^64" 2 "seed" "$DB" run range5.json --db "$DB"
sweep range6.json '{"name": "r", "base": {"robot": "quadruped"}}'
hcase "sweep: an unknown robot" 2 "base.robot" "$DB" run range6.json --db "$DB"
sweep range7.json '{"name": "r", "base": {"masses": "VI"}}'
hcase "sweep: an unknown mass set" 2 "base.masses" "$DB" run range7.json --db "$DB"
sweep empty_axis.json '{"name": "e", "grid": {"seed": []}}'
hcase "sweep: an empty axis" 2 "grid.seed: must be a non-empty array" "$DB" run empty_axis.json --db "$DB"
sweep zip.json '{"name": "z", "zip": {"seed": [1, 2], "starts": [1]}}'
hcase "sweep: zip arrays of different lengths" 2 "zip: arrays must have the same length" "$DB" run zip.json --db "$DB"
sweep badname.json '{"name": "a b/../c", "base": {}}'
hcase "sweep: a name with spaces and slashes" 2 "name: must be a string of letters" "$DB" run badname.json --db "$DB"
sweep noname.json '{"base": {}}'
hcase "sweep: no name" 2 "missing required key 'name'" "$DB" run noname.json --db "$DB"
sweep noruns.json '{"name": "n"}'
hcase "sweep: no runs" 2 "defines no runs" "$DB" run noruns.json --db "$DB"
sweep large.json "{\"name\": \"l\", \"grid\": {\"seed\": [$(seq -s, 1 50)], \"starts\": [$(seq -s, 1 50)]}}"
hcase "sweep: 2,500 runs without --allow-large" 2 "expands to 2500 runs, more than the limit of 2000" "$DB" run large.json --db "$DB"
sweep product.json "{\"name\": \"p\", \"grid\": {\"seed\": [$(seq -s, 1 1000)], \"starts\": [$(seq -s, 1 64)], \"spring.stiffness\": [$(seq -s, 1000 1000 64000)], \"solver.max_iterations\": [$(seq -s, 1 1000)]}}"
hcase "sweep: a grid of 4 billion runs, --allow-large" 2 "expands to 4096000000 runs, more than the limit of 100000 runs" "$DB" run product.json --db "$DB" --allow-large --dry-run
sweep product2.json "{\"name\": \"p\", \"grid\": {\"seed\": [$(seq -s, 1 1000)], \"solver.max_iterations\": [$(seq -s, 1 1000)], \"search.evaluations\": [$(seq -s, 1 1000)], \"search.popsize\": [$(seq -s, 1 1000)], \"weights.torque\": [$(seq -s, 1 1000)], \"weights.velocity\": [$(seq -s, 1 1000)], \"weights.posture\": [$(seq -s, 1 1000)]}}"
hcase "sweep: a grid of over 2^64 runs, --allow-large" 2 "expands to more than 2\^64 runs" "$DB" run product2.json --db "$DB" --allow-large --dry-run
printf '{"name": "i", "include": ["product.json"]}' >inc_product.json
hcase "sweep: including a grid of 4 billion runs" 2 "product.json: expands to 4096000000 runs" "$DB" run inc_product.json --db "$DB" --allow-large --dry-run
hcase "sweep: a bad sweep with no database" 2 "unknown key" "$tmp/absent.db" run unknown.json --db "$tmp/absent.db"

# ---- the command line ----
hcase "run --jobs 2147483647" 2 "jobs" "$DB" run tiny.json --db "$DB" --jobs 2147483647
hcase "run --jobs 99999999999999999999" 2 "jobs" "$DB" run tiny.json --db "$DB" --jobs 99999999999999999999
hcase "run --jobs -1" 2 "jobs" "$DB" run tiny.json --db "$DB" --jobs -1
hcase "run --jobs abc" 2 "jobs" "$DB" run tiny.json --db "$DB" --jobs abc
hcase "run --shard 4/4" 2 "shard" "$DB" run tiny.json --db "$DB" --shard 4/4
hcase "run --shard 1/0" 2 "shard" "$DB" run tiny.json --db "$DB" --shard 1/0
hcase "run --shard -1/2" 2 "shard" "$DB" run tiny.json --db "$DB" --shard -1/2
hcase "run --cross-seed-passes -5" 2 "cross-seed-passes" "$DB" run tiny.json --db "$DB" --cross-seed-passes -5
hcase "run: an unknown option" 2 "--frobnicate" "$DB" run tiny.json --db "$DB" --frobnicate
hcase "optimize --set with no =" 2 "expected KEY=VALUE" "$tmp/absent.db" optimize --set starts
hcase "optimize --set of an unknown key" 2 "unknown key" "$tmp/absent.db" optimize --set no.such.key=1
hcase "optimize --set NaN" 2 "spring.stiffness" "$tmp/absent.db" optimize --set spring.stiffness=nan

# ---- query filters ----
hcase "query --where of an unknown column" 2 "no_such_column" "$DB" query --db "$DB" --where no_such_column=1
hcase "query --where with no operator" 2 "bad filter 'robot': expected COLUMN OP VALUE" "$DB" query --db "$DB" --where robot
hcase "query --where with an empty column" 2 "bad filter '=1'" "$DB" query --db "$DB" --where "=1"
hcase "query --where with SQL in the column" 2 "where|column" "$DB" query --db "$DB" --where "1=1 or robot=x"
hcase "query --where with SQL in the value (bound: no rows)" 0 "^$|no runs|0 rows|key" "$DB" query --db "$DB" --where "robot=x' or '1'='1"
hcase "query --where with a comparison on a text column" 0 "." "$DB" query --db "$DB" --where "robot>=a"
hcase "query --columns of an unknown column" 2 "nope" "$DB" query --db "$DB" --columns key,nope
hcase "query --order-by with SQL" 2 "unknown column 'key; drop table runs'" "$DB" query --db "$DB" --order-by "key; drop table runs"
hcase "query --format xml" 2 "format" "$DB" query --db "$DB" --format xml
hcase "export of an unknown run" 2 "no run|not found|unknown" "$DB" export 0123456789ab --db "$DB"

# ---- writes through sql (read-only connection, authorizer) ----
hcase "sql DELETE" 2 "not authorized|read-only|readonly|only reads" "$DB" sql "delete from runs" --db "$DB"
hcase "sql DROP TABLE" 2 "not authorized|read-only|readonly|only reads" "$DB" sql "drop table runs" --db "$DB"
hcase "sql INSERT" 2 "not authorized|read-only|readonly|only reads" "$DB" sql "insert into sweeps (name) values ('x')" --db "$DB"
hcase "sql UPDATE" 2 "not authorized|read-only|readonly|only reads" "$DB" sql "update runs set status = 'ok'" --db "$DB"
hcase "sql CREATE TABLE" 2 "not authorized|read-only|readonly|only reads" "$DB" sql "create table t (x)" --db "$DB"
hcase "sql PRAGMA user_version =" 2 "not authorized|read-only|readonly|only reads" "$DB" sql "pragma user_version = 99" --db "$DB"
hcase "sql PRAGMA journal_mode = delete" 2 "not authorized|read-only|readonly|only reads" "$DB" sql "pragma journal_mode = delete" --db "$DB"
hcase "sql ATTACH" 2 "not authorized|read-only|readonly|only reads" "$DB" sql "attach database '$tmp/att.db' as a" --db "$DB"
hcase "sql VACUUM INTO" 2 "not authorized|read-only|readonly|only reads" "$DB" sql "vacuum into '$tmp/copy.db'" --db "$DB"
hcase "sql two statements, the second a write" 2 "one statement|not authorized|multiple|only reads" "$DB" sql "select 1; delete from runs" --db "$DB"
hcase "sql load_extension" 2 "not authorized|no such function|only reads" "$DB" sql "select load_extension('/tmp/x.so')" --db "$DB"
hcase "sql a WITH ... DELETE" 2 "not authorized|read-only|readonly|only reads" "$DB" sql "with k as (select key from runs) delete from runs where key in k" --db "$DB"
hcase "sql REINDEX" 2 "not authorized|read-only|readonly|only reads" "$DB" sql "reindex" --db "$DB"
hcase "sql a syntax error" 2 "syntax error" "$DB" sql "selec * from runs" --db "$DB"

# ---- database files that are not databases ----
printf 'this is a text file, not a database\n%.0s' {1..100} >text.db
hcase "db: a text file (status)" 2 "not an SQLite database" "$tmp/text.db" status --db "$tmp/text.db"
hcase "db: a text file (run)" 2 "not an SQLite database" "$tmp/text.db" run tiny.json --db "$tmp/text.db"
hcase "db: a text file (sql)" 2 "not an SQLite database" "$tmp/text.db" sql "select 1" --db "$tmp/text.db"
mkdir dir.db
hcase "db: a directory (query)" 2 "is a directory" "$tmp/dir.db" query --db "$tmp/dir.db"
hcase "db: a directory (run)" 2 "is a directory" "$tmp/dir.db" run tiny.json --db "$tmp/dir.db"
mkfifo fifo.db
hcase "db: a FIFO (status)" 2 "not a regular file" "$tmp/fifo.db" status --db "$tmp/fifo.db"
hcase "db: a FIFO (run)" 2 "not a regular file" "$tmp/fifo.db" run tiny.json --db "$tmp/fifo.db"
hcase "db: /dev/zero (report)" 2 "not a regular file" /dev/zero report table3 --db /dev/zero
hcase "db: /dev/null (run)" 2 "not a regular file" /dev/null run tiny.json --db /dev/null
hcase "db: missing (status)" 2 "no database" "$tmp/absent.db" status --db "$tmp/absent.db"
hcase "db: missing (query)" 2 "no database" "$tmp/absent.db" query --db "$tmp/absent.db"
cp "$DB" corrupt.db
# Overwrite pages 2.. (the schema and data) with garbage, keep the header.
dd if=/dev/urandom of=corrupt.db bs=4096 seek=1 count=4 conv=notrunc status=none
hcase "db: corrupt pages (status)" 4 "database error.*(malformed|corrupt)" "$tmp/corrupt.db" status --db "$tmp/corrupt.db"
hcase "db: corrupt pages (run)" 4 "database error.*(malformed|corrupt)" "$tmp/corrupt.db" run tiny.json --db "$tmp/corrupt.db"
hcase "db: corrupt pages (sql)" 4 "(malformed|corrupt)" "$tmp/corrupt.db" sql "select * from runs" --db "$tmp/corrupt.db"
head -c 100 "$DB" >header_only.db
hcase "db: only the SQLite header (status)" 4 "database error.*(malformed|corrupt|disk image)" "$tmp/header_only.db" status --db "$tmp/header_only.db"
sqlite3 other.db "create table bookmarks (url text); insert into bookmarks values ('https://example.org')"
hcase "db: another program's database (run)" 2 "not a jumpsweep database" "$tmp/other.db" run tiny.json --db "$tmp/other.db"
cp "$DB" newer.db && sqlite3 newer.db "pragma user_version = 999"
hcase "db: a newer schema (run)" 2 "is newer than this jumpsweep|schema version is 999" "$tmp/newer.db" run tiny.json --db "$tmp/newer.db"

echo
echo "cases: $cases"
for c in $(printf '%s\n' "${!by_code[@]}" | sort -n); do echo "exit $c: ${by_code[$c]}"; done
exit $fail
