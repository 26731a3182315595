#!/usr/bin/env bash
# The paper's uniaxial tests (intact and the three flaws, scripts/figure9.sh) on the BBM specimen of its
# creep test (the creep group at the examples' 0.485 mm with Table 7's Burgers contacts and physical
# viscosities), loaded
#   fast/ explicitly at the examples' 0.5 /s (every dashpot locked), and
#   lab/  in physical time at the paper's laboratory rate, 0.04 mm/min over 100 mm = 6.67e-6 /s
#         (docs/uniaxial-physical-time.md): the Burgers contacts creep while the specimen is loaded;
#   control/ucs_intact in physical time at 0.5 /s (the solver's part of the difference).
# Writes OUT_DIR/lab_rate.csv: one row per rate and test with UCS, E50, Poisson's ratio, crack counts,
# coalescence angles, physical duration and cost.
#
# Usage: scripts/lab-rate-study.sh [OUT_DIR] [-- extra flags for `creepdem run`]
#   OUT_DIR default out/lab_rate_study. Environment: CREEPDEM (the binary), JOBS (series at once,
#   default 2, each run on one thread). Finished runs are kept, so an interrupted study resumes.
set -euo pipefail
cd "$(dirname "$0")/.."
out=out/lab_rate_study
if [[ $# -gt 0 && "$1" != "--" ]]; then out=$1; shift; fi
[[ $# -gt 0 && "$1" == "--" ]] && shift
jobs=${JOBS:-2}
mkdir -p "$out"
bbm=(--set contacts.creep_group_radius=0.485e-3 --set 'contacts.creep_contacts="either"'
     --set 'contacts.creep.model="burgers"' --set contacts.creep.kelvin_modulus=0.1e9
     --set contacts.creep.kelvin_viscosity=2.16e11 --set contacts.creep.maxwell_modulus=0.1e9
     --set contacts.creep.maxwell_viscosity=2.16e12 --set contacts.creep.friction=0.5)
# Loading steps of 1e-4 strain (h = 15 s, 0.007 Kelvin times) instead of the example's 2e-5: on the small
# specimen both give UCS 10.26 MPa and E50 1.057 GPa (2026-12-17), and the steps before the peak cost
# 5x less.
lab=(--set 'protocol.solver="implicit"' --set protocol.strain_rate=6.67e-6 --set protocol.strain_increment=1e-4
     --set output.history_every=1)
scripts/figure9.sh "$out/fast" -- "${bbm[@]}" --quiet --threads 1 "$@" > "$out/fast.log" 2>&1 &
(( jobs >= 2 )) || wait
scripts/figure9.sh "$out/lab" -- "${bbm[@]}" "${lab[@]}" --quiet --threads 1 "$@" > "$out/lab.log" 2>&1 &
wait
# The control: the intact test in physical time at 0.5 /s, which separates the effect of the rate from
# that of the solver (quasi-static cascades at fixed platens against dynamic ones).
control=$out/control/ucs_intact
if [[ -f "$control/summary.json" ]] && grep -q '"status": "completed"' "$control/summary.json"; then
  echo "lab-rate-study.sh: $control already done"
else
  "${CREEPDEM:-build/release/creepdem}" run examples/paper/ucs_intact.toml --out "$control" "${bbm[@]}" \
    --set 'protocol.solver="implicit"' --set protocol.strain_increment=1e-4 --set output.history_every=1 --quiet "$@"
fi
python3 - "$out" <<'PY'
import csv, json, sys, pathlib
out = pathlib.Path(sys.argv[1])
tests = ["ucs_intact", "ucs_flaw15", "ucs_flaw45", "ucs_flaw80"]
with open(out / "lab_rate.csv", "w", newline="") as f:
    w = csv.writer(f)
    w.writerow(["rate", "test", "strain_rate_per_s", "ucs_MPa", "e50_GPa", "poisson_ratio", "cracks_tension",
                "cracks_shear", "cracks_under_tension", "coalescence_deg", "physical_time_s", "wall_clock_s"])
    for rate in ["fast", "lab"]:
        for test in tests:
            s = json.load(open(out / rate / test / "summary.json"))
            if s.get("status") != "completed":
                sys.exit(f"lab-rate-study.sh: {out / rate / test} did not complete")
            r = s["results"]
            coal = ";".join(f"{c['angle_from_horizontal_deg']:.0f}" for c in r["crack_pattern"]["coalescence"]
                            if c.get("coalesced"))
            w.writerow([rate, test, r["strain_rate_per_s"], f"{r['ucs_Pa'] / 1e6:.3f}", f"{r['young_modulus_Pa'] / 1e9:.4f}",
                        f"{r['poisson_ratio']:.3f}", r["cracks_tension"], r["cracks_shear"], r["cracks_under_tension"],
                        coal, f"{r.get('physical_time_s', s.get('simulated_time_s', 0.0)):.4g}",
                        f"{s.get('wall_clock_s', 0.0):.0f}"])
print(f"lab-rate-study.sh: {out / 'lab_rate.csv'}")
PY
