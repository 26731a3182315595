#!/usr/bin/env bash
# Reproduces the DEM part of Xia, Liu & Zhou (2021) under its own parameters: runs its studies, keeps
# their results in results/paper-reproduction/ (scripts/record_results.py) and writes the report
# docs/paper-reproduction.md from what is kept there (scripts/paper_report.py reads every number from it).
#
# Usage: scripts/reproduce-paper.sh [--out OUT_DIR] [--rerun] [--report-only] [STUDY ...]
#   STUDY (default: all of them), each into OUT_DIR/<study> (default OUT_DIR out/paper_reproduction):
#     shear_law_study        the four uniaxial tests under each shear-strength law (scripts/shear-law-study.sh);
#                            12 runs of ~10,000 grains, ~35 min on 2 cores
#     creep_physical_time    the paper example examples/paper/creep_physical_time.toml, its pure
#                            parallel-bond twin (creep_pbm_physical_time/, Fig. 7a), `creepdem compose` of the
#                            two (fig7b/) and `creepdem crack-pattern` of the failed specimen (Fig. 8); ~10 min
#     creep_group_study      the creep-group sweep on the small specimen (examples/sweeps/creep_group_study.toml);
#                            35 runs: 25 of a few minutes, 10 of 5-30 min each on one core
#     creep_group_paper_size the paper's 0.45 mm split and the calibrated 0.485 mm on the paper's specimen,
#                            5 seeds each (examples/sweeps/creep_group_paper_size.toml); 25-40 min per run
#                            on one core
#     lab_rate_study         the four uniaxial tests on the BBM specimen at 0.5 /s and at 0.04 mm/min in
#                            physical time (scripts/lab-rate-study.sh); ~1.5 h on 2 cores
#     lab_rate_seeds         the same on three more specimens (examples/sweeps/lab_rate_*seeds_*.toml): ~1 h
#                            on 2 cores for the intact one, ~1-1.5 h more per flaw angle
#   --rerun        run every run of the studies named again, even where a result is recorded
#   --report-only  run nothing: rewrite the report from what is recorded (seconds)
# A study whose runs are all recorded is not run again; a sweep runs only its points not recorded yet
# (its recorded points are put back into OUT_DIR first), so the studies can be made piece by piece, on
# several machines and days. An interrupted study (Ctrl-C) resumes from its checkpoints in OUT_DIR.
# Environment: CREEPDEM (the binary; default build/release/creepdem). Runs use one thread each, two at a time.
set -euo pipefail
cd "$(dirname "$0")/.."
out=out/paper_reproduction
results=results/paper-reproduction
all=(shear_law_study creep_physical_time creep_group_study creep_group_paper_size lab_rate_study lab_rate_seeds)
studies=()
rerun=false
report_only=false
usage="usage: scripts/reproduce-paper.sh [--out OUT_DIR] [--rerun] [--report-only] [STUDY ...] (STUDY: ${all[*]})"
while [[ $# -gt 0 ]]; do
  case "$1" in
    --out) [[ $# -ge 2 ]] || { echo "reproduce-paper.sh: --out needs a folder ($usage)" >&2; exit 2; }; out=$2; shift ;;
    --rerun) rerun=true ;;
    --report-only) report_only=true ;;
    -*) echo "reproduce-paper.sh: unknown option $1 ($usage)" >&2; exit 2 ;;
    *) [[ " ${all[*]} " == *" $1 "* ]] || { echo "reproduce-paper.sh: unknown study '$1' ($usage)" >&2; exit 2; }
       studies+=("$1") ;;
  esac
  shift
done
[[ ${#studies[@]} -gt 0 ]] || studies=("${all[@]}")
bin=${CREEPDEM:-build/release/creepdem}
start=$(date +%s)
if ! $report_only; then
  [[ -x "$bin" ]] || { echo "reproduce-paper.sh: $bin not found: build first (scripts/build.sh) or set CREEPDEM" >&2; exit 2; }
  export CREEPDEM=$bin
  mkdir -p "$out"
  $rerun || python3 scripts/record_results.py restore "$results" "$out"
fi

# Is every run of a study of single runs recorded? (then it is not run again, unless --rerun)
recorded() { ! $rerun && python3 scripts/record_results.py complete "$results" "$1"; }
completed() { [[ -f "$1/summary.json" ]] && grep -q '"status": "completed"' "$1/summary.json"; }
sweep() { "$bin" sweep "examples/sweeps/$1.toml" --out "$out/$1" --jobs 2 --quiet; }

run_study() {
  case "$1" in
    shear_law_study)
      recorded shear_law_study || JOBS=2 scripts/shear-law-study.sh "$out/shear_law_study" -- --threads 1 ;;
    creep_physical_time)
      recorded creep_physical_time && return
      # The paper example and its pure parallel-bond twin (every grain outside the creep group: radius 1 m).
      completed "$out/creep_physical_time" ||
        "$bin" run examples/paper/creep_physical_time.toml --out "$out/creep_physical_time" --threads 1 --quiet &
      completed "$out/creep_pbm_physical_time" ||
        "$bin" run examples/paper/creep_physical_time.toml --set contacts.creep_group_radius=1.0 \
          --out "$out/creep_pbm_physical_time" --threads 1 --quiet &
      wait
      "$bin" crack-pattern "$out/creep_physical_time" --out "$out/creep_physical_time/crack_pattern" > /dev/null  # Fig. 8
      # Fig. 7b: the grains' displacement in the last hold both finished (8 MPa), full size and a thumbnail.
      local fig7b=("$out/creep_pbm_physical_time" "$out/creep_physical_time" --labels "PBM,BBM")
      "$bin" compose "${fig7b[@]}" --out "$out/fig7b" > /dev/null
      "$bin" compose "${fig7b[@]}" --out "$out/fig7b/thumbnail" --panel-width 340 > /dev/null ;;
    creep_group_study | creep_group_paper_size)
      sweep "$1" ;;
    lab_rate_study)
      recorded lab_rate_study || scripts/lab-rate-study.sh "$out/lab_rate_study" ;;
    lab_rate_seeds)
      # The spread of the intact test's rate effect over three more specimens, and of each flawed test's.
      for stem in lab_rate_seeds lab_rate_flaw15_seeds lab_rate_flaw45_seeds lab_rate_flaw80_seeds; do
        sweep "${stem}_fast"
        sweep "${stem}_lab"
      done ;;
  esac
}

if ! $report_only; then
  for study in "${studies[@]}"; do
    echo "reproduce-paper.sh: $study"
    run_study "$study"
    python3 scripts/record_results.py record "$out" "$results"  # after each study: an interruption keeps the rest
  done
fi
python3 scripts/paper_report.py "$results" docs/paper-reproduction.md \
  $($report_only || echo "$(( $(date +%s) - start ))")
