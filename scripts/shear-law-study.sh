#!/usr/bin/env bash
# The paper's uniaxial tests (intact and the three flaws, scripts/figure9.sh) under each reading of the
# bond shear-strength law "tau = c + sigma tan(phi)" (docs/models/parallel-bond.md, "Shear-strength
# law"): pfc (PFC's Mohr-Coulomb, tension lowers the strength), tension_cutoff (tension leaves c) and
# as_printed (the paper's sigma read tension-positive). Writes OUT_DIR/shear_laws.csv: one row per law
# and test with UCS, E50, crack counts by criterion and by the sign of the bond's normal stress at failure.
#
# Usage: scripts/shear-law-study.sh [OUT_DIR] [-- extra flags for `creepdem run`, e.g. --threads 1]
#   OUT_DIR (default out/shear_law_study) gets one scripts/figure9.sh series per law.
# Environment: CREEPDEM (the binary), JOBS (laws run at once, default 1; with JOBS=2 give --threads 1).
# Finished runs are kept, so an interrupted study resumes. 12 runs of ~10,000 grains: about 35 min on
# 2 cores with JOBS=2 -- --threads 1 (2026-12-17).
set -euo pipefail
cd "$(dirname "$0")/.."
out=out/shear_law_study
if [[ $# -gt 0 && "$1" != "--" ]]; then out=$1; shift; fi
[[ $# -gt 0 && "$1" == "--" ]] && shift
jobs=${JOBS:-1}
laws=(pfc tension_cutoff as_printed)
running=0
for law in "${laws[@]}"; do
  scripts/figure9.sh "$out/$law" -- --set "contacts.bond.shear_strength_law=$law" --quiet "$@" \
    > "$out.$law.log" 2>&1 &
  running=$((running + 1))
  if (( running >= jobs )); then wait -n; running=$((running - 1)); fi
done
wait
python3 - "$out" "${laws[@]}" <<'PY'
import csv, json, sys, pathlib
out, laws = pathlib.Path(sys.argv[1]), sys.argv[2:]
tests = ["ucs_intact", "ucs_flaw15", "ucs_flaw45", "ucs_flaw80"]
keys = ["cracks_tension", "cracks_shear", "cracks_under_tension", "cracks_under_compression",
        "tension_cracks_under_compression", "shear_cracks_under_tension"]
with open(out / "shear_laws.csv", "w", newline="") as f:
    w = csv.writer(f)
    w.writerow(["law", "test", "ucs_MPa", "e50_GPa", "poisson_ratio", *keys, "tension_share"])
    for law in laws:
        for test in tests:
            s = json.load(open(out / law / test / "summary.json"))
            if s.get("status") != "completed":
                sys.exit(f"shear-law-study.sh: {out / law / test} did not complete")
            r = s["results"]
            share = r["cracks_tension"] / max(1, r["cracks_tension"] + r["cracks_shear"])
            w.writerow([law, test, f"{r['ucs_Pa'] / 1e6:.2f}", f"{r['young_modulus_Pa'] / 1e9:.3f}",
                        f"{r['poisson_ratio']:.3f}", *[r[k] for k in keys], f"{share:.3f}"])
print(f"shear-law-study.sh: {out / 'shear_laws.csv'}")
PY
