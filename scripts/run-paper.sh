#!/usr/bin/env bash
# `make run`: the paper's experiment (configs/paper.toml) into results/paper/, then its report.
# With SHEARBOX_CONVERGED=1 it also runs configs/paper-converged.toml and sets both side by side.
set -euo pipefail
shearbox=${1:-build/release/shearbox}
cd "$(dirname "$0")/.."

"$shearbox" run configs/paper.toml --out results/paper --force
compare=()
if [ "${SHEARBOX_CONVERGED:-0}" = 1 ]; then
  "$shearbox" run configs/paper-converged.toml --out results/paper-converged --force
  compare=(--compare results/paper-converged)
fi
"$shearbox" report results/paper "${compare[@]}"
echo
echo "results:  $(pwd)/results/paper/   (timeseries.csv, snapshots/, grains.pvd for ParaView, summary.json)"
echo "report:   $(pwd)/results/paper/report/report.html   (figures and the paper's claims; claims.json)"
