#!/usr/bin/env bash
# `shearbox sweep` spread over 2 MPI ranks gives the same files, byte for byte, as on threads.
# Args: SHEARBOX_BINARY SOURCE_DIR
set -euo pipefail
shearbox=$1 source=$2
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
args=("$source/configs/normal-load.toml" --normal-stress 0.5,1 --quiet
      --set shear_box.grain_count=300 --set shear_box.width=0.02 --set shear_box.height=0.04
      --set shear_box.shear_plane=0.008 --set shear_box.shear_distance=2e-4 --set shear_box.consolidation=0.2
      --set shear_box.lid.loading_time=0.05)
"$shearbox" sweep "${args[@]}" --out "$out/threads"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1  # CI runs as root
mpirun -np 2 --oversubscribe "$shearbox" sweep "${args[@]}" --out "$out/mpi"
compared=0
while IFS= read -r f; do
  case "$f" in */summary.json) continue ;; esac  # holds the wall time of the run
  cmp "$out/threads/$f" "$out/mpi/$f"
  compared=$((compared + 1))
done < <(cd "$out/threads" && find . -type f | sort)
[ "$compared" -gt 10 ] || { echo "only $compared files compared"; exit 1; }
echo "mpi sweep: $compared files identical on threads and on 2 ranks"
