#!/usr/bin/env bash
# The leg study (docs/leg.md): sets up and builds, runs sweeps/leg_study.json
# into a database (resumable: finished runs are reused), then writes its
# tables and figure from the database through the Python module.
# With STUDY_ONLY=1 it only makes the tables of an existing database.
#   OUT=dir  (default out/leg)   DB=file (default $OUT/leg.db)   JOBS=n (default all cores)
set -euo pipefail
cd "$(dirname "$0")/.."
OUT=${OUT:-out/leg}
DB=${DB:-$OUT/leg.db}
JOBS=${JOBS:-$(nproc)}
mkdir -p "$OUT"
if [ "${STUDY_ONLY:-0}" != 1 ]; then
  bash scripts/setup.sh jumpsweep _jumpsweep
  rc=0
  ./build/jumpsweep run sweeps/leg_study.json --db "$DB" --jobs "$JOBS" || rc=$?
  if [ "$rc" -ne 0 ] && [ "$rc" -ne 3 ]; then exit "$rc"; fi   # 3: some runs failed; the tables say which
fi
PYTHONPATH=build/python /usr/bin/python3 scripts/leg_study.py "$DB" --out "$OUT"
echo "leg study: database $DB; tables and figure in $OUT"
