#!/usr/bin/env bash
# Leases of dead processes on this host, on real SQLite files and real
# processes: after kill -9 a rerun reclaims the killed process's runs at
# once (not after their 600 s lease) and finishes the sweep; `status` warns
# about them first; a pid that now belongs to another process does not
# keep a lease alive; and a run that ends with runs still leased by live
# processes (here or elsewhere) says so and exits 5.
set -u
JS="$1"
HERE="$(cd "$(dirname "$0")" && pwd)"
SWEEP="$HERE/sweeps/cheap_grid.json"
tmp=$(mktemp -d)
sleeper=""
trap '[ -n "$sleeper" ] && kill "$sleeper" 2>/dev/null; rm -rf "$tmp"' EXIT
fail=0
check() { if eval "$2"; then echo "ok: $1"; else echo "FAIL: $1"; fail=1; fi; }
count() { sqlite3 "$1" "select count(*) from runs where $2"; }
HOST=$(hostname)
N=12

# kill -9 after the first commit, with runs in flight.
"$JS" run "$SWEEP" --db "$tmp/k.db" --jobs 2 >/dev/null 2>&1 &
pid=$!
for _ in $(seq 1 400); do
  [ "$(sqlite3 "$tmp/k.db" "select count(*) from results" 2>/dev/null || echo 0)" -ge 1 ] && break
  sleep 0.05
done
kill -9 "$pid"
wait "$pid" 2>/dev/null
running=$(count "$tmp/k.db" "status = 'running'")
echo "  killed with $running run(s) running, $(count "$tmp/k.db" "status in ('ok','infeasible','failed')") finished"
check "the kill left runs running, under unexpired leases" "[ $running -ge 1 ] && [ \$(count '$tmp/k.db' \"status = 'running' and lease_expires_at > strftime('%s','now') + 500\") -eq $running ]"
out=$("$JS" status --db "$tmp/k.db"); rc=$?
check "status exits 0 and warns about the dead process's runs" "[ $rc -eq 0 ] && grep -q \"warning: $running run(s) 'running' under the lease of a process on this host that is gone (pid $pid)\" <<<\"\$out\""
"$JS" run "$SWEEP" --db "$tmp/k.db" --jobs 2 >"$tmp/re.out" 2>"$tmp/re.err"; rc=$?
check "the rerun reclaims them at once and exits 0" "[ $rc -eq 0 ]"
check "every run finished, none left running" "[ \$(count '$tmp/k.db' \"status in ('ok','infeasible','failed')\") -eq $N ] && [ \$(count '$tmp/k.db' \"status in ('pending','running')\") -eq 0 ]"
check "the sweep was cross-seeded" "grep -q 'cross-seeding: .* converged' '$tmp/re.err'"
out=$("$JS" status --db "$tmp/k.db")
check "status no longer warns" "! grep -q warning <<<\"\$out\""

# A cheap sweep, finished; then one of its runs marked running under a
# lease that expires in 600 s, held by various processes.
printf '{"name": "tiny", "base": {"search.evaluations": 0, "starts": 1, "solver.max_iterations": 2, "search.polish": 0}, "grid": {"spring.stiffness": [1000, 2000]}}' >"$tmp/tiny.json"
"$JS" run "$tmp/tiny.json" --db "$tmp/t.db" --jobs 1 >/dev/null 2>&1
key=$(sqlite3 "$tmp/t.db" "select key from runs order by key limit 1")
lease() {  # lease HOST PID PID_START: the run held by that process
  sqlite3 "$tmp/t.db" "update runs set status = 'running', host = '$1', pid = $2, pid_start = $3, lease_expires_at = strftime('%s','now') + 600 where key = '$key'"
}
identity() {  # what jumpsweep records for a live pid: starttime@boot_id
  local stat; stat=$(cat "/proc/$1/stat")
  echo "$(awk '{print $20}' <<<"${stat##*) }")@$(cat /proc/sys/kernel/random/boot_id)"
}

# The pid is alive but is another process (its start time differs): reused.
lease "$HOST" $$ "'1@$(cat /proc/sys/kernel/random/boot_id)'"
"$JS" run "$tmp/tiny.json" --db "$tmp/t.db" --jobs 1 >/dev/null 2>"$tmp/reuse.err"; rc=$?
check "a reused pid does not hold the lease: reclaimed, exit 0" "[ $rc -eq 0 ] && [ \$(count '$tmp/t.db' \"status = 'running'\") -eq 0 ]"

# A live process of this host holds it (its real identity): not reclaimed,
# and the run says so and exits 5.
sleep 300 & sleeper=$!
lease "$HOST" $sleeper "'$(identity $sleeper)'"
"$JS" run "$tmp/tiny.json" --db "$tmp/t.db" --jobs 1 >/dev/null 2>"$tmp/live.err"; rc=$?
check "a live holder keeps its run: exit 5" "[ $rc -eq 5 ] && [ \$(count '$tmp/t.db' \"status = 'running' and pid = $sleeper\") -eq 1 ]"
check "and the run names the holder" "grep -q \"1 run(s) of this sweep are not finished, held by other processes\" '$tmp/live.err' && grep -q \"1 run(s): host $HOST pid $sleeper, lease expires in\" '$tmp/live.err'"
out=$("$JS" status --db "$tmp/t.db")
check "status does not warn about a live holder" "! grep -q warning <<<\"\$out\""
kill -9 $sleeper; wait $sleeper 2>/dev/null; sleeper=""
out=$("$JS" status --db "$tmp/t.db")
check "once it is killed, status warns" "grep -q \"warning: 1 run(s) 'running'\" <<<\"\$out\""
"$JS" run "$tmp/tiny.json" --db "$tmp/t.db" --jobs 1 >/dev/null 2>&1; rc=$?
check "and the next run reclaims it: exit 0" "[ $rc -eq 0 ] && [ \$(count '$tmp/t.db' \"status = 'running'\") -eq 0 ]"

# Another host's lease is not judged here: exit 5, naming that host.
lease "elsewhere.example" 1 NULL
"$JS" run "$tmp/tiny.json" --db "$tmp/t.db" --jobs 1 >/dev/null 2>"$tmp/other.err"; rc=$?
check "a lease of another host: exit 5, naming it" "[ $rc -eq 5 ] && grep -q 'host elsewhere.example pid 1, lease expires in' '$tmp/other.err'"

# The cross-seeding claim of a killed process is reclaimed at once too.
sqlite3 "$tmp/t.db" "update runs set status = 'ok' where key = '$key'; delete from cross_seed_passes; delete from cross_seed; insert or replace into cross_seed_claims (sweep_name, host, pid, pid_start, lease_expires_at) values ('tiny', '$HOST', $pid, NULL, strftime('%s','now') + 600)"
"$JS" run "$tmp/tiny.json" --db "$tmp/t.db" --jobs 1 >/dev/null 2>"$tmp/cs.err"; rc=$?
check "a dead process's cross-seeding claim: reclaimed, cross-seeded, exit 0" "[ $rc -eq 0 ] && grep -q 'cross-seeding: 1 pass' '$tmp/cs.err'"
exit $fail
