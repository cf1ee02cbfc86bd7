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
# grains steps warmup: fewer timed steps for the big beds, the same warm-up (the bed presses
# together for 100 steps before the timing starts). Each bed runs with the default implicit scheme
# at the paper's step (1e-4 s), then with the explicit scheme at the converged step (2.5e-5 s),
# four times as many steps for the same simulated time.
for scheme in implicit explicit; do
  for spec in "3000 1000 100" "30000 200 100" "300000 30 100" "1000000 10 100"; do
    read -r n steps warmup <<< "$spec"
    [[ "$scheme" == explicit ]] && steps=$((steps * 4))
    best=""
    for ((r = 0; r < repeat; ++r)); do
      line="$("$binary" "$n" "$steps" "$warmup" "$scheme")"
      ns="$(sed -E 's/.*ns_per_grain_step=([0-9.]+).*/\1/' <<< "$line")"
      if [[ -z "$best" ]] || (( $(echo "$ns < $best" | bc -l) )); then best="$ns"; best_line="$line"; fi
    done
    echo "$best_line"
  done
done
