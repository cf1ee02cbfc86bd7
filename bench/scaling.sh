#!/usr/bin/env bash
# The scaling table of docs/performance.md: beds of 3 000, 30 000, 300 000 and 1 000 000 disks
# (bench/scaling.cpp, one process per bed so that the peak memory is that bed's), each the best of
# --repeat runs (default 2: the machine is shared).
#   bench/scaling.sh [--repeat N] [--threads T] [--scaling BINARY]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
binary="$here/../build/release/bench/scaling"
repeat=2
threads=""
while [[ $# -gt 0 ]]; do
  case "$1" in
    --repeat) repeat="$2"; shift 2 ;;
    --threads) threads="$2"; shift 2 ;;
    --scaling) binary="$2"; shift 2 ;;
    *) echo "usage: $0 [--repeat N] [--threads T] [--scaling BINARY]" >&2; exit 2 ;;
  esac
done
[[ -n "$threads" ]] && export OMP_NUM_THREADS="$threads"
# Every bed is timed over the same steps, so that each is measured in the same state: the lattice
# presses together under gravity for 10 ms of simulated time, then the next 10 ms are timed. The bed
# is still settling then (its lists last about 40 steps, and the implicit scheme's sweeps a step
# fall as it settles), so a shorter window for the big beds, as before session 10, caught an earlier
# and cheaper state with fewer rebuilds. Each bed runs with the default implicit scheme at the
# paper's step (1e-4 s: 100 steps), then with the explicit scheme at the converged step (2.5e-5 s:
# 400 steps). A million grains takes about a minute a scheme.
# The repeats go round the table rather than bed by bed, so that each bed's best run is picked from
# over the whole table's time: the host's speed drifts over minutes (docs/performance.md, session
# 11), and a ratio of two beds timed in different spells of it says nothing about the program.
sizes=(3000 30000 300000 1000000)
for scheme in implicit explicit; do
  steps=100
  [[ "$scheme" == explicit ]] && steps=400
  warmup=$steps
  declare -A best=() best_line=()
  for ((r = 0; r < repeat; ++r)); do
    for n in "${sizes[@]}"; do
      line="$("$binary" "$n" "$steps" "$warmup" "$scheme")"
      ns="$(sed -E 's/.*ns_per_grain_step=([0-9.]+).*/\1/' <<< "$line")"
      if [[ -z "${best[$n]:-}" ]] || (( $(echo "$ns < ${best[$n]}" | bc -l) )); then best[$n]="$ns"; best_line[$n]="$line"; fi
    done
  done
  for n in "${sizes[@]}"; do echo "${best_line[$n]}"; done
  unset best best_line
done
