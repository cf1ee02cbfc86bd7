#!/usr/bin/env bash
# LAMMPS against this program on the two peer workloads of ../shared/peer/lammps/ (see
# docs/performance.md). Installs LAMMPS from Debian if it is missing, then runs, one after the
# other on this machine, LAMMPS and shearbox on in.shear2d / bench/lammps-peer.toml and on
# in.shear2d-converged / bench/lammps-peer-converged.toml (shearbox with its default scheme and
# with LAMMPS's own, explicit, scheme), and prints for each the two whole-process wall times, the
# particle-steps per second and the ratio LAMMPS / shearbox. Then the paper's experiment
# (configs/paper.toml) timed the same way, beside LAMMPS's in.shear2d, which has the same grains,
# time step and steps (3 000 disks, 1e-4 s, 50 000 steps) but not the paper's box or recordings;
# the particle-steps per second its summary.json gives (by the run's own clock) follow.
#
#   bench/lammps_compare.sh [--repeat N] [--shearbox BINARY] [--threads T]
#
# With --repeat N each program runs N times and the best (shortest) wall time counts: the machine
# is shared, and the best of several runs is the least disturbed one.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(dirname "$here")"
peer="${SHEARBOX_LAMMPS_PEER:-$root/../shared/peer/lammps}"
shearbox="$root/build/release/shearbox"
repeat=1
threads=0
while [[ $# -gt 0 ]]; do
  case "$1" in
    --repeat) repeat="$2"; shift 2 ;;
    --shearbox) shearbox="$2"; shift 2 ;;
    --threads) threads="$2"; shift 2 ;;
    *) echo "usage: $0 [--repeat N] [--shearbox BINARY] [--threads T]" >&2; exit 2 ;;
  esac
done

lmp=""
for name in lmp lmp_serial lmp_stable; do
  if command -v "$name" > /dev/null 2>&1; then lmp="$(command -v "$name")"; break; fi
done
if [[ -z "$lmp" ]]; then
  echo "LAMMPS is missing: installing the Debian package lammps (scripts/setup.sh)" >&2
  SHEARBOX_WITH_LAMMPS=1 bash "$here/../scripts/setup.sh"
  for name in lmp lmp_serial lmp_stable; do
    if command -v "$name" > /dev/null 2>&1; then lmp="$(command -v "$name")"; break; fi
  done
  [[ -n "$lmp" ]] || { echo "no LAMMPS binary after installing (dpkg -L lammps | grep bin)" >&2; exit 1; }
fi
[[ -x "$shearbox" ]] || { echo "no shearbox binary at $shearbox: build it first (see docs/performance.md)" >&2; exit 1; }

work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

# Whole-process wall time in seconds of the command, the best of $repeat runs.
best_time() {
  local best=""
  for ((r = 0; r < repeat; ++r)); do
    local start end t
    start=$(date +%s.%N)
    "$@" > "$work/out.txt" 2>&1 || { cat "$work/out.txt" >&2; exit 1; }
    end=$(date +%s.%N)
    t=$(echo "$end - $start" | bc -l)
    if [[ -z "$best" ]] || (( $(echo "$t < $best" | bc -l) )); then best="$t"; fi
  done
  echo "$best"
}

grains=3000
# Each workload runs shearbox twice: with its default scheme (implicit dashpots, docs/integrator.md)
# and with the scheme LAMMPS itself uses (explicit dashpots, one visit of each contact a step),
# which is the like-for-like comparison of cost per step. The explicit scheme is beyond its
# guaranteed stability bound at both steps, as LAMMPS is, so it runs with
# integrator.stability_limit = "warn". At 1e-4 s (in.shear2d) the explicit bed boils in both codes;
# at 2.5e-5 s (converged) it comes to rest in both.
explicit=(--set integrator.scheme=explicit --set integrator.stability_limit=warn)
printf "%-22s %-9s %8s %12s %12s %14s %14s %8s\n" workload scheme steps lammps_s shearbox_s lammps_pstep_s shearbox_pstep_s ratio
for pair in "in.shear2d:lammps-peer:50000" "in.shear2d-converged:lammps-peer-converged:200000"; do
  IFS=: read -r input scene steps <<< "$pair"
  t_lmp=$(cd "$work" && best_time "$lmp" -in "$peer/$input" -log "$work/$input.log" -screen none)
  ps_lmp=$(echo "$grains * $steps / $t_lmp" | bc -l)
  for scheme in implicit explicit; do
    extra=()
    [[ "$scheme" == explicit ]] && extra=("${explicit[@]}")
    t_sb=$(best_time "$shearbox" run "$here/$scene.toml" --out "$work/$scene-$scheme" --force --quiet --threads "$threads" "${extra[@]}")
    ps_sb=$(echo "$grains * $steps / $t_sb" | bc -l)
    ratio=$(echo "$t_lmp / $t_sb" | bc -l)
    printf "%-22s %-9s %8d %12.2f %12.2f %14.3g %14.3g %8.2f\n" "$scene" "$scheme" "$steps" "$t_lmp" "$t_sb" "$ps_lmp" "$ps_sb" "$ratio"
  done
  [[ "$input" == in.shear2d ]] && t_lmp_shear2d="$t_lmp"
done

# The paper run: its own box, walls and recordings (everything of Figs 3-9), default scheme.
steps=50000
t_sb=$(best_time "$shearbox" run "$root/configs/paper.toml" --out "$work/paper" --force --quiet --threads "$threads")
ps_sb=$(echo "$grains * $steps / $t_sb" | bc -l)
ps_lmp=$(echo "$grains * $steps / $t_lmp_shear2d" | bc -l)
ratio=$(echo "$t_lmp_shear2d / $t_sb" | bc -l)
printf "%-22s %-9s %8d %12.2f %12.2f %14.3g %14.3g %8.2f\n" "paper (vs in.shear2d)" implicit "$steps" "$t_lmp_shear2d" "$t_sb" "$ps_lmp" "$ps_sb" "$ratio"
summary_rate=$(grep -o '"particle_steps_per_second": *[0-9.e+]*' "$work/paper/summary.json" | grep -o '[0-9.e+]*$')
printf "paper run's summary.json: %.3g particle-steps/s (by the run's own clock, from its first step)\n" "$summary_rate"
