#!/usr/bin/env bash
# Reproduces the DEM part of Xia, Liu & Zhou (2021) under its own parameters and writes the report
# docs/paper-reproduction.md from the run outputs (scripts/paper_report.py reads every number from them).
#
# Usage: scripts/reproduce-paper.sh [OUT_DIR] [--with-paper-size]
#   OUT_DIR (default out/paper_reproduction) gets:
#     shear_law_study/        the four uniaxial tests under each shear-strength law (scripts/shear-law-study.sh)
#     creep_group_study/      the creep-group sweep on the small specimen (examples/sweeps/creep_group_study.toml)
#     creep_group_paper_size/ with --with-paper-size: the paper's 0.45 mm split on the paper's specimen,
#                             5 seeds (examples/sweeps/creep_group_paper_size.toml); not timed yet: at
#                             that split 41 % of the contacts creep and a small-specimen run already
#                             takes 5-30 min on one core
#     creep_physical_time/    the paper example examples/paper/creep_physical_time.toml
#     creep_pbm_physical_time/ its pure parallel-bond twin (no creep group), for Fig. 7a
#     fig7b/                  `creepdem compose` of the two: the grains' displacement in the 8 MPa hold
#     lab_rate_study/         the four uniaxial tests on the BBM specimen at 0.5 /s and at 0.04 mm/min in
#                             physical time (scripts/lab-rate-study.sh)
#     lab_rate_seeds_fast/, lab_rate_seeds_lab/
#                             the intact one on three more specimens at both rates (examples/sweeps/lab_rate_seeds_*.toml)
#     lab_rate_flaw{15,45,80}_seeds_fast/, ..._lab/
#                             the flawed ones on the same three specimens (examples/sweeps/lab_rate_flaw*_seeds_*.toml)
# Environment: CREEPDEM (the binary; default build/release/creepdem).
# Cost on this 2-core machine (2026-12-17): the 12 uniaxial runs ~35 min; the 35 small creep runs ~20 min
# for the 25 with E3 = 1.45 GPa, and 5-30 min each on one core for the 10 with E3 split (the slowest
# part); the paper-size creep runs ~12 min; the lab-rate study ~1.5 h and its seed sweeps ~1 h on 2 cores
# for the intact specimen, ~1-1.5 h more per flaw angle (2026-12-18: 4-13 min per fast point, 10-31 min
# per lab point on one core).
# Finished runs are kept: a second call rewrites the report in
# seconds, an interrupted one (Ctrl-C) resumes where it stopped, and the report shows what has run.
set -euo pipefail
cd "$(dirname "$0")/.."
out=out/paper_reproduction
paper_size=false
for arg in "$@"; do
  case "$arg" in
    --with-paper-size) paper_size=true ;;
    -*) echo "reproduce-paper.sh: unknown option $arg (usage: scripts/reproduce-paper.sh [OUT_DIR] [--with-paper-size])" >&2; exit 2 ;;
    *) out=$arg ;;
  esac
done
bin=${CREEPDEM:-build/release/creepdem}
[[ -x "$bin" ]] || { echo "reproduce-paper.sh: $bin not found: build first (scripts/build.sh) or set CREEPDEM" >&2; exit 2; }
export CREEPDEM=$bin
start=$(date +%s)
mkdir -p "$out"
JOBS=2 scripts/shear-law-study.sh "$out/shear_law_study" -- --threads 1
"$bin" sweep examples/sweeps/creep_group_study.toml --out "$out/creep_group_study" --jobs 2 --quiet
if $paper_size; then
  "$bin" sweep examples/sweeps/creep_group_paper_size.toml --out "$out/creep_group_paper_size" --jobs 2 --quiet
fi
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
"$bin" crack-pattern "$out/creep_physical_time" --out "$out/creep_physical_time/crack_pattern" > /dev/null  # Fig. 8
# Fig. 7b: the grains' displacement in the last hold both finished (8 MPa), full size and a thumbnail.
fig7b=("$out/creep_pbm_physical_time" "$out/creep_physical_time" --labels "PBM,BBM")
"$bin" compose "${fig7b[@]}" --out "$out/fig7b" > /dev/null
"$bin" compose "${fig7b[@]}" --out "$out/fig7b/thumbnail" --panel-width 340 > /dev/null
scripts/lab-rate-study.sh "$out/lab_rate_study"
# The spread of the intact test's rate effect over three more specimens.
"$bin" sweep examples/sweeps/lab_rate_seeds_fast.toml --out "$out/lab_rate_seeds_fast" --jobs 2 --quiet
"$bin" sweep examples/sweeps/lab_rate_seeds_lab.toml --out "$out/lab_rate_seeds_lab" --jobs 2 --quiet
# ... and of each flawed test's.
for flaw in 15 45 80; do
  for rate in fast lab; do
    "$bin" sweep "examples/sweeps/lab_rate_flaw${flaw}_seeds_$rate.toml" --out "$out/lab_rate_flaw${flaw}_seeds_$rate" \
      --jobs 2 --quiet
  done
done
python3 scripts/paper_report.py "$out" docs/paper-reproduction.md "$(( $(date +%s) - start ))"
