#!/usr/bin/env bash
# Where two threads lose time against one: runs one workload under `perf record` (cpu-clock
# sampling; these VMs expose no hardware counters) on one thread and on two, and prints
#   - each run's wall time and the speed-up;
#   - the processor time of each function on one thread and on two (share of the samples times
#     the run's wall time times its threads): a function that costs much more on two threads
#     than on one is waiting for lines the other core holds (docs/performance.md, item 44) or
#     runs on the slower CPU;
#   - on two threads, each thread's share of the samples, and how much of it is waiting (the
#     step's spinning waits are inlined in World::run and World::solve_dashpots_implicit; libgomp
#     and sched_yield are the rebuilds' and the yielding waits).
# A thread busier than the other by far, with the same work, runs on a slower virtual CPU
# (performance.md, "What it would take", session 16). With --pinned, two more two-thread runs
# tell the two apart: thread 0 on CPU 0 and thread 1 on CPU 1, then the other way round. If thread
# 1 has W1/W0 times thread 0's work and CPU 1 takes c times as long as CPU 0 for the same work,
# thread 1 is busy r_a = c W1/W0 times as long as thread 0 in the first run and r_b = (W1/W0)/c in
# the second, so W1/W0 = sqrt(r_a r_b) and c = sqrt(r_a / r_b). Thread 0's work includes the
# serial parts of the steps and of the rebuilds (thread 1 waits through them), so W1/W0 is the
# ratio of all the work, not of the regions' passes alone. This assumes that the CPUs'
# speeds hold over both runs; on these VMs they drift within minutes (performance.md, session 25),
# so take the figures of several sittings.
#
#   bench/thread_costs.sh [--workload peer|converged|paper] [--scheme explicit|implicit]
#                         [--shearbox BINARY] [--top N] [--pinned]
#
# Installs Debian's linux-perf if `perf` is missing. Timings move with the machine's load: compare
# runs of one sitting, alternated.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/.." && pwd)"
shearbox="$root/build/release/shearbox"
workload=converged
scheme=explicit
top=15
pinned=0
while [[ $# -gt 0 ]]; do
  case "$1" in
    --workload) workload="$2"; shift 2 ;;
    --scheme) scheme="$2"; shift 2 ;;
    --shearbox) shearbox="$2"; shift 2 ;;
    --top) top="$2"; shift 2 ;;
    --pinned) pinned=1; shift ;;
    *) echo "usage: $0 [--workload peer|converged|paper] [--scheme explicit|implicit] [--shearbox BINARY] [--top N] [--pinned]" >&2
       exit 2 ;;
  esac
done
case "$workload" in
  peer) config="$here/lammps-peer.toml" ;;
  converged) config="$here/lammps-peer-converged.toml" ;;
  paper) config="$root/configs/paper.toml" ;;
  *) echo "--workload: '$workload' is not one of peer, converged, paper" >&2; exit 2 ;;
esac
extra=()
case "$scheme" in
  implicit) ;;
  explicit) extra=(--set integrator.scheme=explicit --set integrator.stability_limit=warn) ;;
  *) echo "--scheme: '$scheme' is not one of explicit, implicit" >&2; exit 2 ;;
esac
[[ "$top" =~ ^[1-9][0-9]*$ ]] || { echo "--top: '$top' is not a positive whole number" >&2; exit 2; }
[[ -x "$shearbox" ]] || { echo "no shearbox binary at $shearbox: build it first (make build)" >&2; exit 1; }

if ! perf --version > /dev/null 2>&1; then
  echo "perf is missing: installing the Debian package linux-perf (scripts/setup.sh)" >&2
  SHEARBOX_WITH_PERF=1 bash "$here/../scripts/setup.sh"
  perf --version > /dev/null 2>&1 || { echo "no working perf after installing linux-perf" >&2; exit 1; }
fi

work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

# perf record of one run on $2 threads (the environment $3..., if given, set for it); leaves
# $work/t$1.data and the run's output in $work/out$1.
record_as() {
  local name="$1" threads="$2"
  shift 2
  env "$@" perf record -q -F 1000 -o "$work/t$name.data" "$shearbox" run "$config" --out "$work/out$name" --force \
    --quiet --threads "$threads" "${extra[@]}" > "$work/log$name.txt" 2>&1 || { cat "$work/log$name.txt" >&2; exit 1; }
}
record() { record_as "$1" "$1"; }
wall_time() { sed -n 's/.*"wall_time_s": \([0-9.e+-]*\).*/\1/p' "$work/out$1/summary.json"; }
# "share<TAB>pid<TAB>symbol" for every sampled function of run $1.
shares() {
  perf report -i "$work/t$1.data" --no-children --sort pid,symbol -g none --stdio 2> /dev/null |
    awk '/^ *[0-9.]+%/ { share = $1; sub("%", "", share); pid = $2; sub(":.*", "", pid);
                         sym = $0; sub(/^.*\[[.k]\] /, "", sym); sub(/[ -]+$/, "", sym);
                         printf "%s\t%s\t%s\n", share, pid, sym }'
}

record 1
record 2
t1=$(wall_time 1)
t2=$(wall_time 2)
echo "$workload, $scheme scheme: one thread ${t1} s, two threads ${t2} s, speed-up $(awk -v a="$t1" -v b="$t2" 'BEGIN { printf "%.2f", a / b }')x"
echo

shares 1 > "$work/s1.tsv"
shares 2 > "$work/s2.tsv"
printf "%10s %10s %7s  %s\n" "1 thread s" "2 threads s" "ratio" "function (processor time)"
awk -F'\t' -v t1="$t1" -v t2="$t2" -v top="$top" '
  FNR == 1 { file++ }
  file == 1 { one[$3] += $1 / 100 * t1 }
  file == 2 { two[$3] += $1 / 100 * t2 * 2; seen[$3] = 1 }
  END {
    for (f in one) seen[f] = 1
    n = 0
    for (f in seen) { key[++n] = f }
    # largest two-thread cost first (a selection sort: n is small)
    for (a = 1; a <= n; ++a) for (b = a + 1; b <= n; ++b)
      if (two[key[b]] > two[key[a]]) { tmp = key[a]; key[a] = key[b]; key[b] = tmp }
    for (a = 1; a <= n && a <= top; ++a) {
      f = key[a]
      ratio = one[f] >= 0.01 ? sprintf("%.2f", two[f] / one[f]) : "-"  # below 10 ms the ratio is noise
      printf "%10.2f %10.2f %7s  %s\n", one[f], two[f], ratio, substr(f, 1, 100)
    }
  }' "$work/s1.tsv" "$work/s2.tsv"
echo

# "pid<TAB>share<TAB>busy<TAB>wait" for each thread of run $1, thread 0 (the lowest pid) first.
busy_of() {
  awk -F'\t' '
    { total[$2] += $1
      if ($3 ~ /World::run$|solve_dashpots_implicit|sched_yield|^0x0000|gomp/) wait[$2] += $1 }
    END { for (p in total) printf "%s\t%.1f\t%.1f\t%.1f\n", p, total[p], total[p] - wait[p], wait[p] }' "$work/s$1.tsv" |
    sort -n
}

printf "%8s %8s %8s  %s\n" "share %" "busy %" "wait %" "thread of the two-thread run (by pid)"
busy_of 2 | awk -F'\t' '{ printf "%8s %8s %8s  %s\n", $2, $3, $4, $1 }'
[[ "$pinned" == 1 ]] || exit 0

echo
record_as a 2 OMP_PROC_BIND=true 'OMP_PLACES={0},{1}'
record_as b 2 OMP_PROC_BIND=true 'OMP_PLACES={1},{0}'
shares a > "$work/sa.tsv"
shares b > "$work/sb.tsv"
# Thread 1's busy samples over thread 0's.
busy_ratio() { busy_of "$1" | awk -F'\t' 'NR == 1 { b0 = $3 } NR == 2 { b1 = $3 } END { printf "%.4f", b1 / b0 }'; }
ra=$(busy_ratio a)
rb=$(busy_ratio b)
echo "pinned, thread 1 busy over thread 0: ${ra} with thread 1 on CPU 1 ($(wall_time a) s), ${rb} with it on CPU 0 ($(wall_time b) s)"
awk -v a="$ra" -v b="$rb" 'BEGIN {
  printf "thread 1 work over thread 0 work (W1/W0): %.3f\n", sqrt(a * b)
  printf "CPU 1 time over CPU 0 time for the same work: %.3f\n", sqrt(a / b) }'
