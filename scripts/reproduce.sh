#!/usr/bin/env bash
# Reproduces the paper: sets up and builds, runs sweeps/paper.json into a
# database (resumable: finished runs are reused), validates every optimum
# (finer steps, perturbed models, MuJoCo), prints Tables III-VIII and the
# validation of Tables III and VIII, and writes the md/csv/tex tables, the
# HTML report (html/index.html) and the figures into one output folder.
#   OUT=dir  (default out/)   DB=file (default $OUT/jumpsweep.db)   JOBS=n (default all cores)
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh jumpsweep
OUT=${OUT:-out}
DB=${DB:-$OUT/jumpsweep.db}
JOBS=${JOBS:-$(nproc)}
mkdir -p "$OUT/tables" "$OUT/figures"
JS=./build/jumpsweep

rc=0
"$JS" run sweeps/paper.json --db "$DB" --jobs "$JOBS" || rc=$?
if [ "$rc" -ne 0 ] && [ "$rc" -ne 3 ]; then exit "$rc"; fi   # 3: some runs failed; report them

# Every optimum validated (docs/validation.md: finer steps, perturbed
# models, MuJoCo; about a second a run), so that the tables' cells and the
# run pages show it. A failed re-simulation (exit 3) is in the tables.
"$JS" validate --sweep paper --db "$DB" > "$OUT/validation.txt" || [ $? -eq 3 ]

"$JS" report all --db "$DB" --format md
"$JS" report validation3 --db "$DB" --format md
"$JS" report validation8 --db "$DB" --format md
for fmt in md csv tex; do "$JS" report all --db "$DB" --format "$fmt" --out "$OUT/tables" >/dev/null; done
"$JS" report --db "$DB" --format html --out "$OUT/html"
/usr/bin/python3 scripts/figures.py --db "$DB" --out "$OUT/figures"
echo
echo "reproduce: database $DB"
echo "reproduce: tables (md, csv, tex) in $OUT/tables, figures in $OUT/figures"
echo "reproduce: browsable report $OUT/html/index.html"
