#!/usr/bin/env bash
# kill -9 soak: a sweep of RUNS cheap runs, killed with SIGKILL at KILLS
# random moments (each time restarted on the same database), then run to
# the end; its results must equal an uninterrupted run's, per run key, bit
# for bit (every column of `results`, and each run's status and error), and
# no restart may wait on a lease: a killed process's leases are of this host
# and their process is gone, so the restart reclaims them at once (a lease
# otherwise lasts 600 s).
#
#   bash scripts/kill_soak.sh [JUMPSWEEP] [--runs N] [--kills N] [--seed S] [--cross-seed] [--keep DIR]
#
# The runs are cheap (one start, no scouts, 1500 evaluations judged at h only, 30 LM
# iterations; every row's final judge is still the full step ladder: 200
# take about a minute on 2 cores). Without --cross-seed the sweep is run
# with --no-cross-seed (cross-seeding 200 runs replays 40000 motions a pass);
# with it, the kills also land in cross-seeding.
# JUMPSWEEP defaults to build/jumpsweep. Prints, per restart, the time from
# its start to its first claim and to its first finished run, and the
# totals; exit 0 if every check holds. The CTest test kill_soak_test runs a
# short variant (--runs 30 --kills 5 --cross-seed).
set -u
JS=build/jumpsweep
RUNS=200
KILLS=20
SEED=1
KEEP=""
FLAGS=(--no-cross-seed)
while [ $# -gt 0 ]; do
  case "$1" in
    --runs) RUNS=$2; shift 2 ;;
    --kills) KILLS=$2; shift 2 ;;
    --seed) SEED=$2; shift 2 ;;
    --keep) KEEP=$2; shift 2 ;;
    --cross-seed) FLAGS=(); shift ;;
    -*) echo "unknown option $1" >&2; exit 2 ;;
    *) JS=$1; shift ;;
  esac
done
[ -x "$JS" ] || { echo "no jumpsweep binary at '$JS'" >&2; exit 2; }
JS=$(cd "$(dirname "$JS")" && pwd)/$(basename "$JS")
command -v sqlite3 >/dev/null || { echo "needs the sqlite3 command" >&2; exit 2; }
tmp=$(mktemp -d)
if [ -n "$KEEP" ]; then mkdir -p "$KEEP"; tmp=$(cd "$KEEP" && pwd); else trap 'rm -rf "$tmp"' EXIT; fi
fail=0
check() { if eval "$2"; then echo "ok: $1"; else echo "FAIL: $1"; fail=1; fi; }
now() { date +%s.%N; }
since() { echo "$(now) $1" | awk '{printf "%.3f", $1 - $2}'; }  # since T0: seconds, 3 decimals
sq() { [ -e "$1" ] && sqlite3 -readonly -cmd '.timeout 5000' "$@"; }  # never creates a file

# RUNS runs: stiffness x activation angle (10 angles), a tiny search.
angles="-60, -65, -70, -75, -80, -85, -90, -95, -100, -105"
n_k=$(((RUNS + 9) / 10))
ks=$(for ((i = 0; i < n_k; i++)); do printf '%s%d' "$([ $i -gt 0 ] && echo ', ')" $((2000 + 500 * i)); done)
cat >"$tmp/soak.json" <<JSON
{ "name": "soak", "title": "kill -9 soak",
  "base": { "robot": "biarticular", "starts": 1, "search.evaluations": 1500, "solver.max_iterations": 30,
            "search.polish": 0, "search.ladder": "h", "search.scout": 0 },
  "grid": { "spring.stiffness": [$ks], "spring.activation_angle_deg": [$angles] } }
JSON
total=$("$JS" run "$tmp/soak.json" --dry-run --db "$tmp/none.db" 2>/dev/null | sed -n 's/.*: \([0-9]*\) unique runs.*/\1/p' | head -1)
echo "sweep: ${total:-?} runs (asked for $RUNS, rounded up to whole rows of 10 angles), $KILLS kills, seed $SEED, ${FLAGS[*]:-with cross-seeding}"

# The values that must be identical, one line per run key: the run's status
# and error, and every column of `results` (reals with 17 digits: bit for
# bit). No times, hosts or pids: `results` holds none (they are in `runs`).
values() {
  local cols
  cols=$(sq "$1" "select group_concat(case when type = 'REAL' then printf('printf(''%%!.17g'', %s)', name) else printf('quote(%s)', name) end, ' || ''|'' || ') from pragma_table_info('results') where name != 'run_key'")
  sq "$1" "select r.key || ' ' || r.status || ' ' || coalesce(r.error, '') || ' ' || coalesce($cols, 'NO RESULT') from runs r left join results s on s.run_key = r.key order by r.key"
}

# The reference: uninterrupted.
t0=$(now)
"$JS" run "$tmp/soak.json" --db "$tmp/ref.db" --jobs 2 "${FLAGS[@]}" >"$tmp/ref.out" 2>"$tmp/ref.err"; rc=$?
t_ref=$(since "$t0")
check "uninterrupted run exits 0 or 3 (took ${t_ref} s)" "[ $rc -eq 0 ] || [ $rc -eq 3 ]"

# The soak: each kill comes at a random moment within the first
# 2 * t_ref / KILLS s of its process (so the kills spread over the sweep,
# including its cross-seeding), then the next process starts.
RANDOM=$SEED
max_ms=$(awk -v t="$t_ref" -v k="$KILLS" 'BEGIN {printf "%d", 2000 * t / k}')
first_claims=() first_dones=() waits=0 exit5=0
t_soak0=$(now)
for ((k = 1; k <= KILLS + 1; k++)); do
  held=$(sq "$tmp/k.db" "select count(*) from runs where status = 'running'" 2>/dev/null || echo 0)
  ts=$(now)
  "$JS" run "$tmp/soak.json" --db "$tmp/k.db" --jobs 2 "${FLAGS[@]}" >"$tmp/k$k.out" 2>"$tmp/k$k.err" &
  pid=$!
  delay_ms=$((RANDOM * 32768 + RANDOM))
  delay_ms=$((delay_ms % (max_ms > 50 ? max_ms : 50) + 20))
  [ $k -gt "$KILLS" ] && delay_ms=100000000  # the last one runs to the end
  claim="" done1=""
  end_ms=$(($(date +%s%3N) + delay_ms))
  while kill -0 "$pid" 2>/dev/null && [ "$(date +%s%3N)" -lt "$end_ms" ]; do
    if [ -z "$claim" ] && [ "$(sq "$tmp/k.db" "select count(*) from runs where pid = $pid" 2>/dev/null || echo 0)" -gt 0 ]; then
      claim=$(since "$ts")
    fi
    if [ -z "$done1" ] && [ "$(sq "$tmp/k.db" "select count(*) from runs where pid = $pid and status != 'running'" 2>/dev/null || echo 0)" -gt 0 ]; then
      done1=$(since "$ts")
    fi
    sleep 0.02
  done
  if [ $k -le "$KILLS" ]; then
    kill -9 "$pid" 2>/dev/null
    wait "$pid" 2>/dev/null
    rc=killed
  else
    wait "$pid"; rc=$?
  fi
  [ "$rc" = 5 ] && exit5=$((exit5 + 1))
  grep -q 'held by\|lease' "$tmp/k$k.err" && waits=$((waits + 1))
  printf 'process %2d: %3s runs held at its start, %-16s first claim %6s s, first finished run %6s s, exit %s\n' \
    "$k" "$held" "$([ $k -le "$KILLS" ] && echo "killed at ${delay_ms} ms," || echo "not killed,")" \
    "${claim:--}" "${done1:--}" "$rc"
  [ -n "$claim" ] && first_claims+=("$claim")
  [ -n "$done1" ] && first_dones+=("$done1")
done
t_soak=$(since "$t_soak0")
stats() { printf '%s\n' "$@" | sort -g | awk '{a[NR]=$1; s+=$1} END {if (NR) printf "n %d, median %.3f s, max %.3f s, total %.3f s", NR, a[int((NR+1)/2)], a[NR], s; else printf "none"}'; }
echo "restart to first claim: $(stats "${first_claims[@]}")"
echo "restart to first finished run: $(stats "${first_dones[@]}")"
echo "uninterrupted: ${t_ref} s; with $KILLS kills and restarts: ${t_soak} s in all"

check "no restart exited 5 or named a lease" "[ $exit5 -eq 0 ] && [ $waits -eq 0 ]"
check "the last process exits 0 or 3" "[ \"$rc\" = 0 ] || [ \"$rc\" = 3 ]"
check "no run left pending or running" "[ \$(sq '$tmp/k.db' \"select count(*) from runs where status in ('pending','running')\") -eq 0 ]"
check "integrity_check ok" "[ \"\$(sq '$tmp/k.db' 'pragma integrity_check')\" = ok ]"
values "$tmp/ref.db" >"$tmp/ref.values"
values "$tmp/k.db" >"$tmp/k.values"
same=$(comm -12 <(sort "$tmp/ref.values") <(sort "$tmp/k.values") | wc -l)
echo "identical runs: $same of ${total:-?}"
check "every run identical to the uninterrupted run's, bit for bit" \
      "[ $same -eq ${total:-0} ] && [ \$(wc -l <'$tmp/k.values') -eq ${total:-0} ] && cmp -s '$tmp/ref.values' '$tmp/k.values'"
[ ${#FLAGS[@]} -eq 0 ] && check "the sweep was cross-seeded to convergence, as the reference" \
      "[ \"\$(sq '$tmp/k.db' 'select count(*) from cross_seed_passes where improved_runs = 0')\" = \"\$(sq '$tmp/ref.db' 'select count(*) from cross_seed_passes where improved_runs = 0')\" ]"
exit $fail
