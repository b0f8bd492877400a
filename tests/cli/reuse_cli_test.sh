#!/usr/bin/env bash
# Stored motions as starts (MODEL.md §8): optimize --db and run start also
# from the winners of compatible runs already in the database, record the
# donor, and --no-reuse turns it off; other groups and a sweep's own runs
# are never donors.
set -u
JS="$1"
fail=0
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
check() { if eval "$2"; then echo "ok: $1"; else echo "FAIL: $1"; fail=1; fi; }
cheap=(--set starts=1 --set search.evaluations=600 --set search.scout=0 --set search.polish=1 --set solver.max_iterations=20)
rows() { sqlite3 "$tmp/r.db" "select count(*) from starts where origin = 'stored' $1"; }

"$JS" optimize "${cheap[@]}" --set robot=conventional --db "$tmp/r.db" > /dev/null 2> "$tmp/e1"; rc=$?
check "a first run into an empty database exits 0" "[ $rc -eq 0 ]"
check "it has no stored starts" "[ \$(rows '') -eq 0 ] && ! grep -q 'stored motion' '$tmp/e1'"
first=$(sqlite3 "$tmp/r.db" "select key from runs")

"$JS" optimize "${cheap[@]}" --set robot=biarticular --db "$tmp/r.db" > /dev/null 2> "$tmp/e2"; rc=$?
check "a second run of the group exits 0" "[ $rc -eq 0 ]"
check "it says it starts from 1 stored motion" "grep -q 'starting also from 1 stored motion' '$tmp/e2'"
check "its starts record the replay and its polish, with the donor" \
  "[ \$(rows \"and donor_key = '$first'\") -eq 2 ]"

"$JS" optimize "${cheap[@]}" --set robot=monoarticular --db "$tmp/r.db" --no-reuse > /dev/null 2> "$tmp/e3"; rc=$?
check "--no-reuse exits 0 and starts from nothing stored" \
  "[ $rc -eq 0 ] && ! grep -q 'stored motion' '$tmp/e3' && [ \$(rows '') -eq 2 ]"

"$JS" optimize "${cheap[@]}" --set task=broad --db "$tmp/r.db" > /dev/null 2> "$tmp/e4"; rc=$?
check "another group (broad) is offered nothing" "[ $rc -eq 0 ] && ! grep -q 'stored motion' '$tmp/e4' && [ \$(rows '') -eq 2 ]"

# A sweep: its runs start from the loose runs, never from each other.
cat > "$tmp/s.json" <<'JSON'
{ "name": "reuse", "title": "two cheap runs",
  "base": { "robot": "biarticular", "starts": 1, "search.evaluations": 600, "search.scout": 0, "search.polish": 1,
            "solver.max_iterations": 20, "seed": 7 },
  "grid": { "spring.stiffness": [4000, 8000] } }
JSON
"$JS" run "$tmp/s.json" --db "$tmp/r.db" --no-cross-seed > /dev/null 2> "$tmp/e5"; rc=$?
check "the sweep exits 0 and says 2 runs start from stored motions" \
  "[ $rc -eq 0 ] && grep -q 'reuse: 2 run(s) start also from stored motions' '$tmp/e5'"
own=$(sqlite3 "$tmp/r.db" "select count(*) from starts s join sweep_runs m on m.run_key = s.run_key \
  where m.sweep_name = 'reuse' and s.origin = 'stored' and s.donor_key in \
  (select run_key from sweep_runs where sweep_name = 'reuse')")
donors=$(sqlite3 "$tmp/r.db" "select count(distinct s.donor_key) from starts s join sweep_runs m on \
  m.run_key = s.run_key where m.sweep_name = 'reuse' and s.origin = 'stored' and s.pass = 0")
# Each motion is offered once: the loose vertical runs' distinct winners.
motions=$(sqlite3 "$tmp/r.db" "select count(distinct r.free_points_json) from results r join runs u on \
  u.key = r.run_key where u.key not in (select run_key from sweep_runs) and \
  json_extract(u.spec_json, '$.task') = 'vertical'")
check "the sweep's runs replay the loose vertical runs' $motions distinct motions, none of the sweep's own" \
  "[ $own -eq 0 ] && [ $motions -ge 1 ] && [ $donors -eq $motions ]"
exit $fail
