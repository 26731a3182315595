#!/usr/bin/env bash
# Reproduces the DEM part of Xia, Liu & Zhou (2021) under its own parameters and writes the report
# docs/paper-reproduction.md from the run outputs (scripts/paper_report.py reads every number from them).
#
# Usage: scripts/reproduce-paper.sh [OUT_DIR]
#   OUT_DIR (default out/paper_reproduction) gets:
#     shear_law_study/        the four uniaxial tests under each shear-strength law (scripts/shear-law-study.sh)
#     creep_group_study/      the creep-group sweep on the small specimen (examples/sweeps/creep_group_study.toml)
#     creep_group_paper_size/ the paper's 0.45 mm split on the paper's specimen, 5 seeds
#                             (examples/sweeps/creep_group_paper_size.toml)
#     creep_physical_time/    the paper example examples/paper/creep_physical_time.toml
#     creep_pbm_physical_time/ its pure parallel-bond twin (no creep group), for Fig. 7a
# Environment: CREEPDEM (the binary; default build/release/creepdem).
# Cost on this 2-core machine (2026-12-17): about 80 min (35 for the 12 uniaxial runs, 20 for the 35
# small creep runs, 25 for the paper-size creep runs). Finished runs are kept: a second call rewrites
# the report in seconds, an interrupted one resumes where it stopped.
set -euo pipefail
cd "$(dirname "$0")/.."
out=out/paper_reproduction
if [[ $# -gt 0 ]]; then
  [[ "$1" == -* ]] && { echo "reproduce-paper.sh: unknown option $1 (usage: scripts/reproduce-paper.sh [OUT_DIR])" >&2; exit 2; }
  out=$1
fi
bin=${CREEPDEM:-build/release/creepdem}
[[ -x "$bin" ]] || { echo "reproduce-paper.sh: $bin not found: build first (scripts/build.sh) or set CREEPDEM" >&2; exit 2; }
export CREEPDEM=$bin
start=$(date +%s)
mkdir -p "$out"
JOBS=2 scripts/shear-law-study.sh "$out/shear_law_study" -- --threads 1
"$bin" sweep examples/sweeps/creep_group_study.toml --out "$out/creep_group_study" --jobs 2 --quiet
"$bin" sweep examples/sweeps/creep_group_paper_size.toml --out "$out/creep_group_paper_size" --jobs 2 --quiet
dir=$out/creep_physical_time
if [[ -f "$dir/summary.json" ]] && grep -q '"status": "completed"' "$dir/summary.json"; then
  echo "reproduce-paper.sh: $dir already done"
else
  "$bin" run examples/paper/creep_physical_time.toml --out "$dir" --quiet
fi
dir=$out/creep_pbm_physical_time
if [[ -f "$dir/summary.json" ]] && grep -q '"status": "completed"' "$dir/summary.json"; then
  echo "reproduce-paper.sh: $dir already done"
else
  "$bin" run examples/paper/creep_physical_time.toml --set contacts.creep_group_radius=1.0 --out "$dir" --quiet
fi
python3 scripts/paper_report.py "$out" docs/paper-reproduction.md "$(( $(date +%s) - start ))"
