#!/usr/bin/env bash
# The report of a real (reduced) run: the program runs a small shear box, then the report's
# real-run tests read it (every figure drawn and of sensible size, seven claims with the verdicts
# of a fresh evaluation), and `shearbox report` itself must succeed on it. The same for a small
# series (`shearbox sweep`, two stresses): the series report's real-sweep tests read it.
# Args: SHEARBOX_BINARY SOURCE_DIR
set -euo pipefail
shearbox=$(realpath "$1") source=$(realpath "$2")
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
"$shearbox" run "$source/configs/paper.toml" --out "$out/run" --quiet \
  --set shear_box.grain_count=400 --set shear_box.width=0.03 --set shear_box.height=0.05 \
  --set shear_box.shear_plane=0.008 --set shear_box.consolidation=0.4 --set shear_box.shear_distance=1.2e-3 \
  --set 'shear_box.record.snapshots_at=[0.0, 5e-4, 1.2e-3]'
cd "$source/report" && SHEARBOX_REPORT_RUN="$out/run" MPLBACKEND=Agg /usr/bin/python3 -m unittest tests.test_real_run
"$shearbox" report "$out/run" > "$out/report.log"
test -s "$out/run/report/report.html" && test -s "$out/run/report/claims.json"
"$shearbox" sweep "$source/configs/normal-load.toml" --normal-stress 0.5,1 --out "$out/sweep" --quiet \
  --set shear_box.grain_count=300 --set shear_box.width=0.02 --set shear_box.height=0.04 \
  --set shear_box.shear_plane=0.008 --set shear_box.shear_distance=5e-4 --set shear_box.consolidation=0.2 \
  --set shear_box.lid.loading_time=0.05
cd "$source/report" && SHEARBOX_REPORT_SWEEP="$out/sweep" MPLBACKEND=Agg /usr/bin/python3 -m unittest tests.test_real_sweep
echo "report of a reduced run and a reduced series: ok"
