#!/usr/bin/env bash
# Merge the shard databases of a jumpsweep array job into $OUT/merged.db.
# Submitted by scripts/slurm/submit with --dependency=afterok:<array job id>;
# by hand:
#
#   sbatch --output="$OUT/logs/merge_%j.out" \
#          --export=ALL,JUMPSWEEP=/abs/jumpsweep,SWEEP=/abs/sweep.json,OUT=/abs/out,SHARDS=$SHARDS \
#          scripts/slurm/merge.sbatch
#
# The merge is keyed by run key (content hash) and idempotent: rerunning it,
# e.g. after resubmitting a failed shard, only adds what changed; it refuses
# (exit 2) when the same run's own search differs between two databases.
# With SWEEP set, the sweep is then cross-seeded on the merged database.
#
#SBATCH --job-name=jumpsweep-merge
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=1
set -u

for v in JUMPSWEEP OUT; do
  if [ -z "${!v:-}" ]; then
    echo "merge.sbatch: $v is not set (pass it with sbatch --export=ALL,$v=...)" >&2
    exit 2
  fi
done
shopt -s nullglob
shards=("$OUT"/shards/shard_*.db)
if [ ${#shards[@]} -eq 0 ]; then
  echo "merge.sbatch: no shard databases in $OUT/shards" >&2
  exit 2
fi
if [ -n "${SHARDS:-}" ]; then
  for ((i = 0; i < SHARDS; i++)); do
    if [ ! -e "$OUT/shards/shard_$i.db" ]; then
      echo "merge.sbatch: $OUT/shards/shard_$i.db is missing (task $i never ran?)" >&2
      exit 2
    fi
  done
fi

"$JUMPSWEEP" merge "$OUT/merged.db" "${shards[@]}" || exit $?
# Cross-seeding needs every run of the sweep, so it runs here, on the merged
# database: `run` finds every run finished and does only the passes.
if [ -n "${SWEEP:-}" ]; then
  "$JUMPSWEEP" run "$SWEEP" --db "$OUT/merged.db" --jobs "${SLURM_CPUS_PER_TASK:-1}"; rc=$?
  if [ $rc -ne 0 ] && [ $rc -ne 3 ]; then exit $rc; fi
fi
"$JUMPSWEEP" status --db "$OUT/merged.db"
