#!/usr/bin/env bash
# jumpsweep validate and report validation3: rows stored per run (both MuJoCo
# replays and the verdict), bad input -> exit 2 with nothing written, the
# validation table rendered, the paper table's (not performed) mark, and a
# database validated before schema 10.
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
bad "${key:0:8}" --db "$tmp/v.db" --mujoco-kp 0 "mujoco-kp must be a positive number"
bad "${key:0:8}" --db "$tmp/v.db" --mujoco-kv -1 "mujoco-kv must be a number >= 0"
bad "${key:0:8}" --db "$tmp/v.db" --mujoco-step -1e-4 "mujoco-step must be a positive number"
bad "${key:0:8}" --db "$tmp/v.db" --mujoco-step 0.5 "mujoco-step must be at most 0.01 s"
bad "${key:0:8}" --db "$tmp/v.db" --mujoco-timeconst nan "mujoco-timeconst must be a positive number"
bad "${key:0:8}" --db "$tmp/v.db" --mujoco-step-tolerance 0 "mujoco-step-tolerance must be a positive number"
bad "${key:0:8}" --db "$tmp/v.db" --mujoco-max-halvings 13 "mujoco-max-halvings must be an integer from 0 to 12"
bad "${key:0:8}" --db "$tmp/v.db" --mujoco-torque-limit -5 "mujoco-torque-limit must be a number >= 0"
bad "${key:0:8}" --db "$tmp/v.db" --verdict-tracking-deg 0 "verdict-tracking-deg must be a positive number"
bad "${key:0:8}" --db "$tmp/v.db" --verdict-value-tolerance 1.5 "verdict-value-tolerance must be a number in"
check "bad input wrote nothing" "[ \"\$(sha256sum '$tmp/v.db' | cut -d' ' -f1)\" = '$sum' ]"

out=$("$JS" validate "${key:0:10}" --db "$tmp/v.db"); rc=$?
check "validate RUN exits 0" "[ $rc -eq 0 ]"
check "validate prints step size, robustness, both MuJoCo replays and the verdict" "grep -q 'step size' <<<\"\$out\" && grep -q 'robustness' <<<\"\$out\" && grep -q 'mujoco-limited (servos limited to 20.20 N m):' <<<\"\$out\" && grep -q 'mujoco (servos unlimited):' <<<\"\$out\" && grep -q 'verdict: ' <<<\"\$out\""
# 4 step rows (h, h/2, h/4, h/8) and the ladder's verdict, 10 robustness
# scenarios (conventional: no spring), 2 MuJoCo.
q() { sqlite3 "$tmp/v.db" "$1"; }
check "17 validation rows stored" "[ \$(q \"select count(*) from validation where run_key = '$key'\") -eq 17 ]"
check "MuJoCo rows ok with a height" "[ \$(q \"select count(*) from validation where kind = 'mujoco' and status = 'ok' and performance_m is not null\") -eq 2 ]"
check "the limited row: 20.2 N m servos, a verdict, its figures" "[ \"\$(q \"select servo_torque_limit_Nm, performed is not null, verdict is not null, comparison_performance_m = source_performance_m, tracking_error_knee_deg is not null, slip_toe_mm is not null, peak_normal_toe_N > 0, flights >= 1, mujoco_timestep_s > 0, step_change_m < 5e-4 from validation where scenario = 'mujoco-limited'\")\" = '20.2|1|1|1|1|1|1|1|1|1' ]"
check "the unlimited row: no limit, no verdict" "[ \"\$(q \"select servo_torque_limit_Nm is null, performed is null, tracking_error_knee_deg is not null from validation where scenario = 'mujoco'\")\" = '1|1|1' ]"
"$JS" validate --all --db "$tmp/v.db" --json > "$tmp/v.json"; rc=$?
check "validate --all --json exits 0" "[ $rc -eq 0 ]"
check "rewriting keeps one row per scenario" "[ \$(q 'select count(*) from validation') -eq 17 ]"
check "--json has the rows and the limited replay's verdict" "/usr/bin/python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); r=d[0][\"rows\"]; assert len(d) == 1 and len(r) == 17; m={x[\"scenario\"]: x for x in r}; assert m[\"mujoco-limited\"][\"replay\"][\"performed\"] in (True, False) and m[\"mujoco-limited\"][\"replay\"][\"servo_torque_limit_Nm\"] == 20.2 and m[\"mujoco\"][\"replay\"][\"performed\"] is None' '$tmp/v.json'"

# The verdict in the reports. A tracking tolerance no replay meets: not performed.
"$JS" validate "$key" --db "$tmp/v.db" --no-robust --verdict-tracking-deg 1e-6 > "$tmp/strict.txt"; rc=$?
check "validate --verdict-tracking-deg 1e-6 exits 0" "[ $rc -eq 0 ]"
check "... not performed, for its tracking" "grep -q 'verdict: NOT PERFORMED (.*tracking error' '$tmp/strict.txt' && [ \$(q \"select performed from validation where scenario = 'mujoco-limited'\") -eq 0 ]"
t3=$("$JS" report table3 --db "$tmp/v.db")
check "report table3 marks the cell (not performed)" "grep -q '| Maximum jump height (m) | [0-9.]* (not performed) (paper' <<<\"\$t3\" && grep -q 'miss: tracking error 1' <<<\"\$t3\""
v3=$("$JS" report validation3 --db "$tmp/v.db")
check "report validation3 gives the verdict and the replay table" "grep -q 'NOT PERFORMED: .*tracking error' <<<\"\$v3\" && grep -q '### MuJoCo replays' <<<\"\$v3\" && grep -q '| conventional | limited (20.20 N m) |' <<<\"\$v3\" && grep -q '| conventional | unlimited |' <<<\"\$v3\""
"$JS" report --format html --out "$tmp/html" --db "$tmp/v.db" > /dev/null; rc=$?
check "the HTML report marks the cell and its run page gives the verdict and the replays" "[ $rc -eq 0 ] && grep -q 'class=\"engine mark\">[0-9.]* (not performed)<' '$tmp/html/index.html' && grep -q 'Torque-limited robot (MuJoCo replay with force-limited servos): <strong class=\"mark\">not performed</strong> — .*tracking error' '$tmp/html/runs/${key:0:12}.html' && grep -q '<caption>MuJoCo replays' '$tmp/html/runs/${key:0:12}.html'"
# Tolerances every replay meets: performed, and the mark is gone.
"$JS" validate "$key" --db "$tmp/v.db" --no-robust --verdict-tracking-deg 45 --verdict-value-tolerance 0.5 > "$tmp/lenient.txt"; rc=$?
check "validate with lenient verdict settings: performed" "[ $rc -eq 0 ] && grep -q 'verdict: performed' '$tmp/lenient.txt' && [ \$(q \"select performed from validation where scenario = 'mujoco-limited'\") -eq 1 ]"
check "report table3: no mark when performed" "! \"$JS\" report table3 --db '$tmp/v.db' | grep -q 'not performed'"
# A servo limit far above the torque needed: the two replays agree.
"$JS" validate "$key" --db "$tmp/v.db" --no-robust --mujoco-torque-limit 1000 > /dev/null; rc=$?
check "--mujoco-torque-limit 1000: limited equals unlimited" "[ $rc -eq 0 ] && [ \"\$(q \"select count(distinct performance_m), min(servo_torque_limit_Nm) from validation where kind = 'mujoco'\")\" = '1|1000.0' ]"
# A verdict on a value the run no longer has (cross-seeding improves values in place) is not shown.
"$JS" validate "$key" --db "$tmp/v.db" --no-robust --verdict-tracking-deg 1e-6 > /dev/null
q "update results set performance_m = performance_m + 0.01, jump_height_m = jump_height_m + 0.01"
check "a stale verdict marks nothing" "! \"$JS\" report table3 --db '$tmp/v.db' | grep -q 'not performed'"
q "update results set performance_m = performance_m - 0.01, jump_height_m = jump_height_m - 0.01"

# A database validated before schema 10 (one unlimited 'mujoco' row, no
# replay columns): a writing command migrates it, the report reads the old
# row as the unlimited replay and judges nothing.
cp "$tmp/v.db" "$tmp/old.db"
cols=$(sed -n 's/^ALTER TABLE validation ADD COLUMN \([a-z_A-Z]*\) .*/\1/p' "$(dirname "$0")/../../schema/010_mujoco_limited.sql")
for c in $cols; do sqlite3 "$tmp/old.db" "alter table validation drop column $c"; done
sqlite3 "$tmp/old.db" "delete from validation where scenario = 'mujoco-limited'; pragma user_version = 8"
check "the downgraded copy has no schema-10 columns" "[ \$(sqlite3 '$tmp/old.db' \"select count(*) from pragma_table_info('validation') where name = 'verdict'\") -eq 0 ]"
"$JS" optimize --set task=broad --set robot=conventional --set search.evaluations=24 --set starts=0 --set search.polish=0 --db "$tmp/old.db" > /dev/null; rc=$?
check "a writing command migrates the old database" "[ $rc -eq 0 ] && [ \$(sqlite3 '$tmp/old.db' 'pragma user_version') -ge 10 ] && [ \$(sqlite3 '$tmp/old.db' \"select count(*) from validation where scenario = 'mujoco' and performed is null and servo_torque_limit_Nm is null\") -eq 1 ]"
old3=$("$JS" report validation3 --db "$tmp/old.db")
check "report validation3 shows the old row as the unlimited replay, not judged" "grep -q 'not judged (no torque-limited replay)' <<<\"\$old3\" && grep -q '| conventional | unlimited |' <<<\"\$old3\""

table=$("$JS" report validation3 --db "$tmp/v.db"); rc=$?
check "report validation3 exits 0" "[ $rc -eq 0 ]"
check "report validation3 shows the cell, others missing" "grep -q '| conventional | ${key:0:12} (' <<<\"\$table\" && grep -q 'missing' <<<\"\$table\""
msg=$("$JS" report validation3 --db "$tmp/v.db" --drift-threshold 0 2>&1); rc=$?
check "--drift-threshold 0 exits 2" "[ $rc -eq 2 ]"
"$JS" report validation3 --db "$tmp/v.db" --format csv --out "$tmp/t" > /dev/null; rc=$?
check "report validation3 --format csv --out writes the file" "[ $rc -eq 0 ] && [ -s '$tmp/t/validation3.csv' ]"
# A co-design run is validated at its winning design (its leg, masses and
# spring), not at the spec's nominal values: its re-simulation at h is its
# stored value, to the bit.
"$JS" optimize --set robot=conventional --design leg.foot_length=0.16:0.26 --design masses=0.2:3 \
  --set search.evaluations=600 --set starts=1 --set search.polish=1 --set solver.max_iterations=5 \
  --db "$tmp/cd.db" > /dev/null 2>&1
cdkey=$(sqlite3 "$tmp/cd.db" "select key from runs where status = 'ok' limit 1")
check "the co-design run is ok" "[ -n '$cdkey' ]"
cdout=$("$JS" validate "${cdkey:0:12}" --db "$tmp/cd.db" --no-mujoco --no-robust --json); rc=$?
check "validate of a co-design run exits 0" "[ $rc -eq 0 ]"
check "a co-design run re-simulates at h to its stored value (its own design)" "/usr/bin/python3 -c '
import json, sys
v = json.load(sys.stdin)[0]
h = [r for r in v[\"rows\"] if r[\"kind\"] == \"step\" and r[\"dt_s\"] == 0.005]
assert h and h[0][\"performance_m\"] == v[\"stored_performance_m\"] and h[0][\"feasible\"], (h, v[\"stored_performance_m\"])
' <<<\"\$cdout\""
exit $fail
