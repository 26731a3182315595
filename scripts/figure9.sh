#!/usr/bin/env bash
# The paper's Figure 9 (Xia et al. 2021, Sect. 2.5): uniaxial compression of the intact specimen and of
# the specimens with a 25 mm flaw at 15, 45 and 80 degrees, composed side by side.
#
# Usage: scripts/figure9.sh [OUT_DIR] [-- extra flags for `creepdem run`, e.g. --threads 2]
#   OUT_DIR (default out/figure9) gets one run directory per example and compose/ with
#   stress_strain.png (all curves), final_cracks.png and crack_rose.png (one panel per run) and
#   figures.csv (UCS, E50, cracks, main cluster, wing-crack and coalescence angles).
# Environment: CREEPDEM (the binary; default build/release/creepdem). Runs that already finished
# (summary.json with status "completed") are kept and interrupted ones resume from their checkpoint, so an
# interrupted series carries on where it stopped.
# Each 50 mm x 100 mm run takes a while (~10,000 grains); docs/crack-pattern.md.
set -euo pipefail
cd "$(dirname "$0")/.."
out=out/figure9
if [[ $# -gt 0 && "$1" != "--" ]]; then out=$1; shift; fi
[[ $# -gt 0 && "$1" == "--" ]] && shift
bin=${CREEPDEM:-build/release/creepdem}
[[ -x "$bin" ]] || { echo "figure9.sh: $bin not found: build first (scripts/build.sh) or set CREEPDEM" >&2; exit 2; }
examples=(ucs_intact ucs_flaw15 ucs_flaw45 ucs_flaw80)
labels=(intact "flaw 15 deg" "flaw 45 deg" "flaw 80 deg")
dirs=()
resume_flags=()
args=("$@")
for ((i = 0; i < ${#args[@]}; i++)); do
  case ${args[i]} in
    --quiet) resume_flags+=(--quiet) ;;
    --threads) resume_flags+=(--threads "${args[i + 1]}") ;;
  esac
done
for name in "${examples[@]}"; do
  toml=examples/paper/$name.toml
  [[ -f "$toml" ]] || { echo "figure9.sh: $toml is missing" >&2; exit 2; }
  dir=$out/$name
  if [[ -f "$dir/summary.json" ]] && grep -q '"status": "completed"' "$dir/summary.json"; then
    echo "figure9.sh: $name already done ($dir)"
  elif [[ -f "$dir/checkpoint.bin" ]] && grep -q '"status": "interrupted"' "$dir/summary.json" 2>/dev/null; then
    # An interrupted run continues from its checkpoint, bit-identical to an uninterrupted one
    # (docs/checkpoints.md); resume takes only the thread count and --quiet of the run's flags.
    "$bin" resume "$dir" "${resume_flags[@]}"
  else
    "$bin" run "$toml" --out "$dir" "$@"
  fi
  dirs+=("$dir")
done
"$bin" compose "${dirs[@]}" --out "$out/compose" --title "Uniaxial compression, pre-flawed specimens (Xia et al. 2021, Fig. 9)" \
  --labels "$(IFS=,; echo "${labels[*]}")"
echo "figure9.sh: results in $out/compose/"
