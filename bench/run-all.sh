#!/usr/bin/env bash
# `make bench`: every speed figure of docs/performance.md, one after the other on this machine
# (they time nothing against a limit; read them as ratios from one run on one machine):
#   1. 1 thread vs 2 threads write byte-identical outputs (bench/threads_identical.sh);
#   2. Google Benchmark: contact forces, neighbour build, integrator step (engine_bench), and a
#      snapshot's files formatted and written (output_bench);
#   3. LAMMPS against shearbox on the two peer workloads (bench/lammps_compare.sh; installs the
#      Debian lammps package if no lmp is on the path);
#   4. beds of 3 000 to 1 000 000 grains: particle-steps/s and peak bytes per grain (scaling.sh).
#   bench/run-all.sh [BUILD_DIR=build/release]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
build="$(cd "${1:-$here/../build/release}" && pwd)"
echo "== 1 thread against 2 threads"
bash "$here/threads_identical.sh" "$build/shearbox"
echo "== Google Benchmark (one thread)"
OMP_NUM_THREADS=1 "$build/bench/engine_bench" --benchmark_min_time=0.5
"$build/bench/output_bench" --benchmark_min_time=0.5
echo "== LAMMPS against shearbox"
bash "$here/lammps_compare.sh" --shearbox "$build/shearbox" --threads 2
echo "== scaling"
bash "$here/scaling.sh" --scaling "$build/bench/scaling" --repeat 1
