#!/usr/bin/env bash
# The sweep engine on real SQLite files: kill -9 at several points and
# resume; two processes sharing one database; --jobs 1 == --jobs 2;
# bad sweeps write nothing (exit 2).
set -u
JS="$1"
HERE="$(cd "$(dirname "$0")" && pwd)"
SWEEP="$HERE/sweeps/cheap_grid.json"
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail=0
check() { if eval "$2"; then echo "ok: $1"; else echo "FAIL: $1"; fail=1; fi; }
rows() {  # the result rows that must be identical, by key
  sqlite3 "$1" "select key, status, printf('%.17g', jump_height_m), printf('%.17g', objective), takeoff_time_s from v_results order by key"
}
N=12

# Reference: one uninterrupted run.
"$JS" run "$SWEEP" --db "$tmp/ref.db" --jobs 2 >/dev/null 2>&1; rc=$?
check "uninterrupted run exits 0 or 3" "[ $rc -eq 0 ] || [ $rc -eq 3 ]"
check "reference has $N finished runs" "[ \$(sqlite3 '$tmp/ref.db' \"select count(*) from runs where status in ('ok','infeasible','failed')\") -eq $N ]"

# kill -9 at several points, then resume to completion.
for delay in 0.2 0.5 0.9 1.4; do
  "$JS" run "$SWEEP" --db "$tmp/k.db" --jobs 2 >/dev/null 2>&1 &
  pid=$!
  sleep "$delay"
  kill -9 "$pid" 2>/dev/null
  wait "$pid" 2>/dev/null
done
done_before=$(sqlite3 "$tmp/k.db" "select count(*) from runs where status in ('ok','infeasible','failed')")
echo "finished before the final resume: $done_before of $N"
# The killed processes' leases have not expired, but their processes, on
# this host, are gone: the resume reclaims their runs at once.
"$JS" run "$SWEEP" --db "$tmp/k.db" --jobs 2 >/dev/null 2>&1
check "after kills and resume: exactly $N runs" "[ \$(sqlite3 '$tmp/k.db' 'select count(*) from runs') -eq $N ]"
check "after kills and resume: none pending or running" "[ \$(sqlite3 '$tmp/k.db' \"select count(*) from runs where status in ('pending','running')\") -eq 0 ]"
check "integrity_check ok" "[ \"\$(sqlite3 '$tmp/k.db' 'pragma integrity_check')\" = ok ]"
check "results identical to the uninterrupted run" "[ \"\$(rows '$tmp/k.db')\" = \"\$(rows '$tmp/ref.db')\" ]"
check "no duplicated samples" "[ \$(sqlite3 '$tmp/k.db' 'select count(*) from (select run_key, k, count(*) c from samples group by run_key, k having c > 1)') -eq 0 ]"

# Ctrl-C: exit 130, finished runs kept, in-flight runs back to pending.
# (a slower sweep, so that runs are in flight when the signal comes; the
# signal comes once one run is finished and another is running)
printf '{"name": "slow", "base": {"starts": 4, "solver.max_iterations": 150, "search.evaluations": 0}, "grid": {"spring.stiffness": [3000, 6000, 9000, 12000, 15000, 18000]}}' > "$tmp/slow.json"
"$JS" run "$tmp/slow.json" --db "$tmp/ref_slow.db" --jobs 2 >/dev/null 2>&1
"$JS" run "$tmp/slow.json" --db "$tmp/int.db" --jobs 2 >/dev/null 2>"$tmp/int.err" &
pid=$!
finished_sql="select key || ' ' || attempts || ' ' || finished_at from runs where status in ('ok','infeasible','failed') order by key"
for _ in $(seq 600); do  # up to 60 s
  n_done=$(sqlite3 "$tmp/int.db" "select count(*) from runs where status in ('ok','infeasible','failed')" 2>/dev/null)
  n_running=$(sqlite3 "$tmp/int.db" "select count(*) from runs where status = 'running'" 2>/dev/null)
  [ "${n_done:-0}" -ge 1 ] && [ "${n_running:-0}" -ge 1 ] && break
  sleep 0.1
done
in_flight=$(sqlite3 "$tmp/int.db" "select group_concat(quote(key)) from runs where status = 'running'" 2>/dev/null)
kill -INT "$pid"
wait "$pid"; rc=$?
check "SIGINT exits 130" "[ $rc -eq 130 ]"
check "SIGINT says what it kept" "grep -q 'interrupted: finished runs are kept, in-flight runs returned to pending' '$tmp/int.err'"
check "SIGINT came with a run finished and a run in flight (done ${n_done:-0}, running ${n_running:-0})" \
      "[ ${n_done:-0} -ge 1 ] && [ ${n_running:-0} -ge 1 ]"
check "SIGINT leaves nothing running" "[ \$(sqlite3 '$tmp/int.db' \"select count(*) from runs where status = 'running'\") -eq 0 ]"
check "SIGINT returned the runs in flight to pending (or they finished)" \
      "[ -n \"$in_flight\" ] && [ \$(sqlite3 '$tmp/int.db' \"select count(*) from runs where key in (${in_flight:-''}) and status = 'pending'\") -ge 1 ] && [ \$(sqlite3 '$tmp/int.db' \"select count(*) from runs where key in (${in_flight:-''}) and status not in ('pending','ok','infeasible','failed')\") -eq 0 ]"
check "SIGINT kept every finished run with its result" \
      "[ \$(sqlite3 '$tmp/int.db' \"select count(*) from runs r join results s on s.run_key = r.key where r.status in ('ok','infeasible')\") -eq \$(sqlite3 '$tmp/int.db' \"select count(*) from runs where status in ('ok','infeasible')\") ] && [ \$(sqlite3 '$tmp/int.db' \"select count(*) from runs where status in ('ok','infeasible','failed')\") -ge ${n_done:-1} ]"
kept=$(sqlite3 "$tmp/int.db" "$finished_sql")
"$JS" run "$tmp/slow.json" --db "$tmp/int.db" --jobs 2 >/dev/null 2>&1
check "after SIGINT, a rerun completes with the same results" "[ \"\$(rows '$tmp/int.db')\" = \"\$(rows '$tmp/ref_slow.db')\" ] && [ \$(sqlite3 '$tmp/int.db' 'select count(*) from results') -eq 6 ]"
check "the rerun did not redo the runs finished before SIGINT" \
      "[ -z \"\$(comm -23 <(echo \"\$kept\") <(sqlite3 '$tmp/int.db' \"\$finished_sql\"))\" ]"

# Two processes on one database share the work.
"$JS" run "$SWEEP" --db "$tmp/two.db" --jobs 1 >"$tmp/a.out" 2>"$tmp/a.err" &
p1=$!
"$JS" run "$SWEEP" --db "$tmp/two.db" --jobs 1 >"$tmp/b.out" 2>"$tmp/b.err" &
p2=$!
wait $p1; r1=$?; wait $p2; r2=$?
check "two processes exit cleanly" "[ $r1 -ne 1 ] && [ $r2 -ne 1 ]"
check "no 'database is locked' reached the user" "! grep -qi 'locked' '$tmp/a.err' '$tmp/b.err'"
check "two processes: every run finished once" "[ \$(sqlite3 '$tmp/two.db' \"select count(*) from runs where status in ('ok','infeasible','failed') and attempts = 1\") -eq $N ]"
check "two processes: both did work" "[ \$(sqlite3 '$tmp/two.db' 'select count(distinct pid) from runs') -eq 2 ]"
check "two processes: same results" "[ \"\$(rows '$tmp/two.db')\" = \"\$(rows '$tmp/ref.db')\" ]"

# --jobs 1 and --jobs 2 give equal rows.
"$JS" run "$SWEEP" --db "$tmp/j1.db" --jobs 1 >/dev/null 2>&1
check "--jobs 1 equals --jobs 2" "[ \"\$(rows '$tmp/j1.db')\" = \"\$(rows '$tmp/ref.db')\" ]"

# Shard layouts: shards merged, then cross-seeded on the merged database
# (as the Slurm merge job does), equal the unsharded run bit for bit.
for n in 2 3; do
  parts=()
  for ((i = 0; i < n; i++)); do
    "$JS" run "$SWEEP" --shard "$i/$n" --db "$tmp/sh${n}_$i.db" --jobs $((1 + i % 2)) >/dev/null 2>&1
    parts+=("$tmp/sh${n}_$i.db")
  done
  "$JS" merge "$tmp/sh$n.db" "${parts[@]}" >/dev/null
  "$JS" run "$SWEEP" --db "$tmp/sh$n.db" --jobs 2 >/dev/null 2>&1
  check "$n shards + merge + cross-seed equal the unsharded run" "[ \"\$(rows '$tmp/sh$n.db')\" = \"\$(rows '$tmp/ref.db')\" ]"
done
check "the reference sweep was cross-seeded to convergence" "[ \$(sqlite3 '$tmp/ref.db' 'select count(*) from cross_seed_passes where improved_runs = 0') -eq 1 ]"

# A rerun skips everything.
out=$("$JS" run "$SWEEP" --db "$tmp/ref.db" --dry-run)
check "dry run: all cached" "grep -q '0 to run, $N cached' <<<\"\$out\""

# Shards: disjoint, covering, stable.
all=$("$JS" run "$SWEEP" --dry-run | awk '/^(run|cached) /{print $2}' | sort)
parts=$(for i in 0 1 2 3; do "$JS" run "$SWEEP" --shard "$i/4" --dry-run | awk '/^(run|cached) /{print $2}'; done | sort)
check "shards 0..3 of 4 cover the sweep exactly once" "[ \"\$all\" = \"\$parts\" ] && [ \$(wc -l <<<\"\$all\") -eq $N ]"
"$JS" run "$SWEEP" --shard 4/4 --dry-run >/dev/null 2>&1; rc=$?
check "--shard 4/4 is bad input" "[ $rc -eq 2 ]"

# Bad sweeps: exit 2, nothing written.
printf '{"name": "bad", "base": {"spring.stifness": 1}, "grid": {"spring.stiffness": []}}' > "$tmp/bad.json"
msg=$("$JS" run "$tmp/bad.json" --db "$tmp/bad.db" 2>&1); rc=$?
check "bad sweep exits 2" "[ $rc -eq 2 ]"
check "bad sweep names the key and suggests" "grep -q \"did you mean 'spring.stiffness'\" <<<\"\$msg\""
check "bad sweep writes no database" "[ ! -e '$tmp/bad.db' ]"
exit $fail
