#!/usr/bin/env bash
# Runs bench/threads-check.toml (25 200 grains) with 1 and with 2 threads and checks that every
# CSV output is byte-identical (the engine promises results independent of the number of
# threads: fixed colour order, fixed-block reductions). Twice: as the file says (the implicit
# scheme, 20 steps, every one recorded), and with the explicit scheme at 2.5e-5 s recorded every
# 20 steps, so that the steps in between fold their finish into the next (World::step). Then a
# reduced paper shear box.
#   bench/threads_identical.sh [SHEARBOX_BINARY]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
shearbox="${1:-$here/../build/release/shearbox}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
explicit=(--set integrator.scheme=explicit --set integrator.stability_limit=warn --set simulation.time_step=2.5e-5
          --set output.interval=5e-4)
status=0
for variant in implicit explicit; do
  extra=()
  [[ "$variant" == explicit ]] && extra=("${explicit[@]}")
  for t in 1 2; do
    "$shearbox" run "$here/threads-check.toml" --out "$work/$variant-t$t" --force --quiet --threads "$t" "${extra[@]}" \
      > "$work/$variant-t$t.log" 2>&1 || { cat "$work/$variant-t$t.log"; exit 1; }
  done
  for f in "$work/$variant-t1"/*.csv; do
    name="$(basename "$f")"
    if cmp -s "$f" "$work/$variant-t2/$name"; then
      echo "identical ($variant): $name ($(wc -l < "$f") lines)"
    else
      echo "DIFFERENT ($variant): $name with 1 and 2 threads"; cmp "$f" "$work/$variant-t2/$name" || true; status=1
    fi
  done
  [[ -f "$work/$variant-t1/trajectories.csv" ]] || { echo "no trajectories.csv written ($variant)"; status=1; }
done
# The paper's shear box, reduced to 1 200 grains (enough for two threads) and 0.2 mm of shear: its
# probes also sum over the pairs and grains on both threads.
box=(--set shear_box.grain_count=1200 --set shear_box.consolidation=0.1 --set shear_box.shear_distance=2e-4)
for t in 1 2; do
  "$shearbox" run "$here/../configs/paper.toml" --out "$work/box-t$t" --force --quiet --threads "$t" "${box[@]}" \
    > "$work/box-t$t.log" 2>&1 || { cat "$work/box-t$t.log"; exit 1; }
done
for f in "$work/box-t1"/*.csv; do
  name="$(basename "$f")"
  if cmp -s "$f" "$work/box-t2/$name"; then
    echo "identical (shear box): $name ($(wc -l < "$f") lines)"
  else
    echo "DIFFERENT (shear box): $name with 1 and 2 threads"; cmp "$f" "$work/box-t2/$name" || true; status=1
  fi
done
[[ -f "$work/box-t1/timeseries.csv" ]] || { echo "no timeseries.csv written (shear box)"; status=1; }
exit $status
