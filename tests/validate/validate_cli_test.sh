#!/usr/bin/env bash
# jumpsweep validate and report validation3: rows stored per run, bad input
# -> exit 2 with nothing written, the validation table rendered.
set -u
JS="$1"
fail=0
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
check() { if eval "$2"; then echo "ok: $1"; else echo "FAIL: $1"; fail=1; fi; }

# A small stored run: Table III's conventional cell with a tiny search.
"$JS" optimize --set robot=conventional --set search.evaluations=240 --set starts=1 \
  --set search.polish=0 --set solver.max_iterations=5 --db "$tmp/v.db" > /dev/null; rc=$?
check "optimize --db exits 0" "[ $rc -eq 0 ]"
key=$(sqlite3 "$tmp/v.db" "select key from runs limit 1")

sum=$(sha256sum "$tmp/v.db" | cut -d' ' -f1)
bad() {  # args..., expected text
  local want="${@: -1}"
  msg=$("$JS" validate "${@:1:$#-1}" 2>&1 >/dev/null); rc=$?
  check "validate $* exits 2" "[ $rc -eq 2 ]"
  check "validate $* says '$want'" "grep -q -- \"$want\" <<<\"\$msg\""
}
bad --db "$tmp/v.db" "exactly one of"
bad ffff0000 --db "$tmp/v.db" "no run with key"
bad XYZ --db "$tmp/v.db" "not hexadecimal"
bad --sweep nosuch --db "$tmp/v.db" "no sweep named"
bad "${key:0:8}" --db "$tmp/missing.db" "no database"
check "bad input wrote nothing" "[ \"\$(sha256sum '$tmp/v.db' | cut -d' ' -f1)\" = '$sum' ]"

out=$("$JS" validate "${key:0:10}" --db "$tmp/v.db"); rc=$?
check "validate RUN exits 0" "[ $rc -eq 0 ]"
check "validate prints step size, robustness and MuJoCo" "grep -q 'step size' <<<\"\$out\" && grep -q 'robustness' <<<\"\$out\" && grep -q 'mujoco:' <<<\"\$out\""
# 4 step rows (h, h/2, h/4, h/8) and the ladder's verdict, 10 robustness
# scenarios (conventional: no spring), 1 MuJoCo.
check "16 validation rows stored" "[ \$(sqlite3 '$tmp/v.db' \"select count(*) from validation where run_key = '$key'\") -eq 16 ]"
check "MuJoCo row ok with a height" "[ \$(sqlite3 '$tmp/v.db' \"select count(*) from validation where scenario = 'mujoco' and status = 'ok' and performance_m is not null\") -eq 1 ]"
"$JS" validate --all --db "$tmp/v.db" --json > "$tmp/v.json"; rc=$?
check "validate --all --json exits 0" "[ $rc -eq 0 ]"
check "rewriting keeps one row per scenario" "[ \$(sqlite3 '$tmp/v.db' 'select count(*) from validation') -eq 16 ]"
check "--json has the rows" "/usr/bin/python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); assert len(d) == 1 and len(d[0][\"rows\"]) == 16' '$tmp/v.json'"

table=$("$JS" report validation3 --db "$tmp/v.db"); rc=$?
check "report validation3 exits 0" "[ $rc -eq 0 ]"
check "report validation3 shows the cell, others missing" "grep -q '| conventional | ${key:0:12} (' <<<\"\$table\" && grep -q 'missing' <<<\"\$table\""
msg=$("$JS" report validation3 --db "$tmp/v.db" --drift-threshold 0 2>&1); rc=$?
check "--drift-threshold 0 exits 2" "[ $rc -eq 2 ]"
"$JS" report validation3 --db "$tmp/v.db" --format csv --out "$tmp/t" > /dev/null; rc=$?
check "report validation3 --format csv --out writes the file" "[ $rc -eq 0 ] && [ -s '$tmp/t/validation3.csv' ]"
exit $fail
