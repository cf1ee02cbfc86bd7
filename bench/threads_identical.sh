#!/usr/bin/env bash
# Runs bench/threads-check.toml (25 200 grains, 20 steps) with 1 and with 2 threads and checks
# that every CSV output is byte-identical (the engine promises results independent of the
# number of threads: fixed colour order, fixed-block reductions).
#   bench/threads_identical.sh [SHEARBOX_BINARY]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
shearbox="${1:-$here/../build/release/shearbox}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
for t in 1 2; do
  "$shearbox" run "$here/threads-check.toml" --out "$work/t$t" --force --quiet --threads "$t" > /dev/null
done
status=0
for f in "$work"/t1/*.csv; do
  name="$(basename "$f")"
  if cmp -s "$f" "$work/t2/$name"; then
    echo "identical: $name ($(wc -l < "$f") lines)"
  else
    echo "DIFFERENT: $name with 1 and 2 threads"; cmp "$f" "$work/t2/$name" || true; status=1
  fi
done
[[ -f "$work/t1/trajectories.csv" ]] || { echo "no trajectories.csv written"; status=1; }
exit $status
