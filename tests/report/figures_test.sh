#!/usr/bin/env bash
# figures_test.sh JUMPSWEEP: run the cheap smoke sweep into a temp database,
# then scripts/figures.py on it; fig4_profiles.png must be written.
# Exits 77 (CTest: skipped) without matplotlib/numpy.
set -euo pipefail

bin=${1:?usage: figures_test.sh PATH_TO_JUMPSWEEP}
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
repo=$(cd "$here/../.." && pwd)
py=/usr/bin/python3

if ! "$py" -c 'import matplotlib, numpy' 2>/dev/null; then
  echo "figures_test: SKIP: $py lacks matplotlib/numpy (python3-matplotlib, python3-numpy)"
  exit 77
fi

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

"$bin" run "$repo/sweeps/examples/smoke.json" --db "$tmp/s.db" --jobs 2

if ! "$py" "$repo/scripts/figures.py" --db "$tmp/s.db" --out "$tmp/fig"; then
  echo "figures_test: FAIL: figures.py exited non-zero" >&2
  exit 1
fi

for f in fig4_profiles.png fig5_power.png; do
  if [[ ! -s "$tmp/fig/$f" ]]; then
    echo "figures_test: FAIL: $f missing or empty" >&2
    ls -la "$tmp/fig" >&2 || true
    exit 1
  fi
done

# A missing database must be a clear non-zero exit.
if "$py" "$repo/scripts/figures.py" --db "$tmp/does-not-exist.db" --out "$tmp/x" 2>"$tmp/err"; then
  echo "figures_test: FAIL: figures.py accepted a missing database" >&2
  exit 1
fi
grep -q "does not exist" "$tmp/err"

echo "figures_test: OK ($(ls "$tmp/fig" | wc -l) files)"
