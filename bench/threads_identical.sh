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
# run_both NAME CONFIG EXPECTED_CSV [OPTIONS...]: the configuration on 1 and on 2 threads, then
# every CSV, VTP and PVD file of the two runs (the snapshots' folder too) compared byte for byte.
run_both() {
  local name="$1" config="$2" expected="$3"
  shift 3
  for t in 1 2; do
    "$shearbox" run "$config" --out "$work/$name-t$t" --force --quiet --threads "$t" "$@" \
      > "$work/$name-t$t.log" 2>&1 || { cat "$work/$name-t$t.log"; exit 1; }
  done
  local csv
  while read -r csv; do
    local f="$work/$name-t1/$csv"
    if cmp -s "$f" "$work/$name-t2/$csv"; then
      echo "identical ($name): $csv ($(wc -l < "$f") lines)"
    else
      echo "DIFFERENT ($name): $csv with 1 and 2 threads"; cmp "$f" "$work/$name-t2/$csv" || true; status=1
    fi
  done < <(cd "$work/$name-t1" && find . -type f \( -name '*.csv' -o -name '*.vtp' -o -name '*.pvd' \) | sort)
  # summary.json too, but for its timings (the critical failure, the budgets, the solver's counts).
  local untimed='import json, sys
d = json.load(open(sys.argv[1]))
for k in ("wall_time_s", "neighbor_rebuild_wall_time_s", "recording_wall_time_s", "particle_steps_per_second"):
    d.pop(k, None)
print(json.dumps(d, sort_keys=True))'
  if cmp -s <(/usr/bin/python3 -c "$untimed" "$work/$name-t1/summary.json") \
            <(/usr/bin/python3 -c "$untimed" "$work/$name-t2/summary.json"); then
    echo "identical ($name): summary.json but for its timings"
  else
    echo "DIFFERENT ($name): summary.json with 1 and 2 threads"; status=1
  fi
  [[ -f "$work/$name-t1/$expected" ]] || { echo "no $expected written ($name)"; status=1; }
}
run_both implicit "$here/threads-check.toml" trajectories.csv
run_both explicit "$here/threads-check.toml" trajectories.csv "${explicit[@]}"
# The paper's shear box, reduced to 1 200 grains (enough for two threads) and 0.2 mm of shear: its
# probes also sum over the pairs and grains on both threads, and the two threads format its
# snapshots' files between them.
run_both shear-box "$here/../configs/paper.toml" timeseries.csv \
  --set shear_box.grain_count=1200 --set shear_box.consolidation=0.1 --set shear_box.shear_distance=2e-4
exit $status
