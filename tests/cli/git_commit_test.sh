#!/usr/bin/env bash
# git_commit_test.sh JUMPSWEEP REPO: the commit the binary reports and stamps
# on the runs it stores is REPO's HEAD. The commit is read at build time, so
# after a commit and a rebuild (without re-running CMake) it must be the new
# one. Exits 77 (CTest: skipped) when REPO is not a git checkout.
set -euo pipefail

bin=${1:?usage: git_commit_test.sh PATH_TO_JUMPSWEEP REPO}
repo=${2:?usage: git_commit_test.sh PATH_TO_JUMPSWEEP REPO}

if ! head=$(git -C "$repo" rev-parse --short=12 HEAD 2>/dev/null); then
  echo "git_commit_test: SKIP: $repo is not a git checkout"
  exit 77
fi

version=$("$bin" --version)
if [[ "$version" != *"commit $head)"* ]]; then
  echo "git_commit_test: FAIL: '$version' does not name HEAD $head (rebuild after a commit?)" >&2
  exit 1
fi

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# The cheapest stored run: one local start of one iteration, no global search.
"$bin" optimize --set starts=1 --set search.evaluations=0 --set search.polish=0 \
  --set solver.max_iterations=1 --db "$tmp/r.db" --json > /dev/null
stamped=$(sqlite3 "$tmp/r.db" "select git_commit from runs")
if [[ "$stamped" != "$head" ]]; then
  echo "git_commit_test: FAIL: the stored run has git_commit '$stamped', HEAD is $head" >&2
  exit 1
fi
echo "git_commit_test: OK ($head)"
