#!/usr/bin/env bash
# scripts/leg_study.py end to end on a small real database: a cheap sweep of
# the study's name and shape (two thigh fractions, two feet, a co-design
# case; tiny budgets), run by the binary; the tables and the figure come out
# through the Python module, and their values are the database's.
# Usage: leg_study_test.sh JUMPSWEEP REPO PYTHONPATH
set -u
JS="$1"; REPO="$2"; export PYTHONPATH="$3"
fail=0
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
check() { if eval "$2"; then echo "ok: $1"; else echo "FAIL: $1"; fail=1; fi; }

cheap='"search.evaluations": 300, "starts": 1, "search.polish": 1, "solver.max_iterations": 3'
cat > "$tmp/leg_study.json" <<JSON
{ "name": "leg_study", "include": ["ratio.json", "foot.json", "codesign.json"] }
JSON
cat > "$tmp/ratio.json" <<JSON
{ "name": "leg_ratio", "base": { "task": "vertical", "leg.start": "stable-squat", $cheap },
  "grid": { "robot": ["conventional", "biarticular"] },
  "zip": { "leg.thigh": [0.2036, 0.254], "leg.calf": [0.3054, 0.255] } }
JSON
cat > "$tmp/foot.json" <<JSON
{ "name": "leg_foot", "base": { "task": "vertical", "leg.start": "stable-squat", $cheap },
  "grid": { "robot": ["conventional", "biarticular"] },
  "zip": { "leg.heel": [0.08, 0.1], "leg.toe": [0.08, 0.1] } }
JSON
cat > "$tmp/codesign.json" <<JSON
{ "name": "leg_codesign", "base": { "task": "vertical", "robot": "conventional", $cheap,
  "design": { "leg.thigh_fraction": [0.4, 0.55], "leg.foot_length": [0.16, 0.26] } } }
JSON
"$JS" run "$tmp/leg_study.json" --db "$tmp/leg.db" --jobs 2 > /dev/null 2>&1; rc=$?
check "the small leg sweep runs" "[ $rc -eq 0 ] || [ $rc -eq 3 ]"
out=$(/usr/bin/python3 "$REPO/scripts/leg_study.py" "$tmp/leg.db" --out "$tmp/out" 2>&1); rc=$?
check "leg_study.py exits 0" "[ $rc -eq 0 ]"
check "it writes the tables and the figure" "[ -s '$tmp/out/leg_study.md' ] && [ -s '$tmp/out/leg_study.png' ]"
check "the tables have the thigh fractions, the feet and the co-design run" \
  "grep -q '^| 0.4 |' '$tmp/out/leg_study.md' && grep -q '^| 0.16 |' '$tmp/out/leg_study.md' && grep -q '^| conventional | 0 |' '$tmp/out/leg_study.md'"
# The paper leg's conventional value in the table is the database's best for that leg.
want=$(sqlite3 "$tmp/leg.db" "select printf('%.4f', max(s.performance_m)) from runs r join results s on s.run_key = r.key
  where r.status = 'ok' and r.spec_json like '%\"leg.start\":\"stable-squat\"%' and r.spec_json not like '%leg.thigh%'
  and r.spec_json not like '%leg.heel%' and r.spec_json like '%\"robot\":\"conventional\"%'")
check "the paper leg's value is the database's ($want)" "[ -n '$want' ] && grep -q \"^| 0.499 | 110.0 | $want \" '$tmp/out/leg_study.md'"
exit $fail
