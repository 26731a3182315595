#!/usr/bin/env bash
# The creep-life curve of the small Burger's Bonded Model specimen (docs/creep-life.md): single-stage
# creep tests in physical time at 0.70-0.97 of the specimen's strength, each held for up to a year,
# and the law t_f = A exp(-b sigma/sigma_c) fitted to their times to failure.
#
#   scripts/creep-life.sh [OUT] [SEED]      (default out/creep_life, seed 7: examples/creep_life/creep_life.toml)
#
# 1. The highest ratio's test runs first, alone: it measures the specimen's strength (OUT/ratio_0.95/strength).
# 2. The other ratios run as a sweep (two at a time) at that strength (OUT/sweep, its sweep.csv); they are
#    dense at 0.74-0.80, where the time to failure grows without bound (the long-term strength).
# 3. creepdem creep-life writes OUT/creep_life.csv (stress_ratio,stress_Pa,time_to_failure_s,failed),
#    OUT/creep_life.json (the fit) and OUT/creep_life.png (log time against the ratio).
# About 10 minutes on two cores (2026-12-17: 22 ratios). Re-running it reuses the runs that completed.
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/creep_life}
seed=${2:-7}
scripts/setup.sh >/dev/null
scripts/build.sh release >/dev/null
bin=build/release/creepdem
base=examples/creep_life/creep_life.toml
mkdir -p "$out"
export OMP_WAIT_POLICY=${OMP_WAIT_POLICY:-PASSIVE}

first="$out/ratio_0.95"
if ! grep -q '"status": "completed"' "$first/summary.json" 2>/dev/null; then
  "$bin" run "$base" --out "$first" --threads 2 --no-pictures --set "simulation.seed=$seed" \
    --set "specimen.file=\"$out/specimen_seed$seed.csv\"" --set "protocol.stress_ratios=[0.95]"
fi
strength=$(python3 -c 'import json,sys; print(repr(json.load(open(sys.argv[1]))["results"]["ucs_Pa"]))' "$first/strength/summary.json")
echo "creep-life: the specimen's strength is $strength Pa"

cat > "$out/creep_life_sweep.toml" <<TOML
# Written by scripts/creep-life.sh: the creep-life points other than 0.95, at the strength measured by ratio_0.95.
base = "$(pwd)/$base"
seeds = [$seed]
results = ["failed", "failure.time_in_stage_s", "stages.0.stress_Pa", "cracks_tension", "cracks_shear"]
[grid]
"protocol.stress_ratios" = [[0.70], [0.74], [0.76], [0.77], [0.775], [0.78], [0.79], [0.80], [0.85], [0.90], [0.955], [0.96], [0.961], [0.962], [0.964], [0.965], [0.968], [0.97], [0.783], [0.785], [0.787]]
"protocol.strength" = [$strength]
TOML
"$bin" sweep "$out/creep_life_sweep.toml" --out "$out/sweep" --jobs 2 --threads 1
"$bin" creep-life "$out/sweep" "$first" --out "$out" --title "creep life of the small BBM specimen (seed $seed)"
