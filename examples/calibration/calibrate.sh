#!/usr/bin/env bash
# The calibration example (README.md here, docs/calibration.md): fit the analytic BBM and Burgers
# models to the SYNTHETIC multi-stage creep curve lab_synthetic.csv, calibrate the DEM Burgers
# contacts of a tiny specimen to the BBM fit and compare the calibrated DEM run with the curve
# (steps 1 and 2 are the two commands a user runs; the rest is for reference).
# Run from the repository root: examples/calibration/calibrate.sh [path/to/creepdem]
set -euo pipefail
creepdem=${1:-build/release/creepdem}
lab=examples/calibration/lab_synthetic.csv
out=out/calibration
export OMP_WAIT_POLICY=PASSIVE

# 1. Lab curve -> BBM parameters with standard errors (fit.json).
"$creepdem" fit --model bbm "$lab" --out "$out/fit_bbm"

# 2. BBM parameters -> DEM micro-parameters: short creep runs of the first stage (2 MPa, 24 h) on a
#    411-grain specimen, 5-13 s each (docs/calibration.md section 9.2). Exit 1 = not converged.
#    --lab: then one verification run of the best parameters over all five laboratory stages
#    (creep/verify/, ~10 s), compared with the curve per stage and overall: creep/compare.json, the
#    overlay creep/compare.png, and per stage whether it matches (docs/calibration.md section 9.3).
"$creepdem" calibrate-creep examples/calibration/creep_tiny.toml --fit "$out/fit_bbm/fit.json" \
  --lab "$lab" --tolerance 0.01 --out "$out/creep"

# 3. The analytic Burgers body, for reference.
"$creepdem" fit --model burgers "$lab" --out "$out/fit_burgers"

# 4. For reference, the uncalibrated five-stage creep example (about 5 min on 2 cores).
history=out/creep_small/history.csv
if [[ ! -f "$history" ]]; then
  "$creepdem" run examples/creep_small.toml
fi
"$creepdem" compare "$history" "$lab" --out "$out/compare"
