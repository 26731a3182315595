#!/usr/bin/env python3
"""Multi-stage creep at a confining stress, in physical time: the usual creep test for soft rock,
composed from creepdem's stages with no C++.

The small Burger's Bonded Model specimen of examples/creep_small.toml (20 mm x 40 mm, the paper's
Table 7 contacts with physical viscosities) between two platens and two servo-controlled side walls:
relaxed, consolidated isotropically to sigma_3 = 2 MPa, then held at axial stresses sigma_1 of 6, 8,
10, 12 and 14 MPa for 24 h each, in physical time (exact exponential Burgers steps between FIRE
equilibrium solves, bond failures located in time; docs/creep-physical-time.md) while the side walls
keep sigma_3. Writes out/python/confined_creep/: history.csv, cracks.csv, summary.json and
strain_time.png (axial and lateral strain against time, drawn by matplotlib from the returned arrays).

Run:  python3 examples/python/confined_creep.py     (about 2-5 minutes on 2 cores)
"""

import pathlib
import tomllib

import _package  # noqa: F401  (finds the build's creepdem)
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import creepdem  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[2]
OUT = ROOT / "out" / "python" / "confined_creep"
CONFINING_STRESS = 2e6                       # sigma_3 [Pa]
STAGES = [6e6, 8e6, 10e6, 12e6, 14e6]        # sigma_1 [Pa]
DURATION = 86400.0                           # s per stage (24 h)

with open(ROOT / "examples" / "creep_small.toml", "rb") as f:
    table = tomllib.load(f)
table["name"] = "confined_creep"
table["protocol"] = {"kind": "creep", "stresses": STAGES, "duration": DURATION, "solver": "implicit"}
table["output"] = {"history_every": 1000, "vtk": True}
scenario = creepdem.scenario_from_dict(table)
specimen = creepdem.obtain_specimen(scenario, progress=True)

columns = ["physical_time", "stage", "target_stress", "axial_strain", "axial_stress", "lateral_strain",
           "lateral_stress", "step_h", "rejected_steps", "relaxation_cycles", "cracks_tension", "cracks_shear", "cracks"]
test = creepdem.LabTest(scenario, specimen, out_dir=OUT, columns=columns, side_walls=True, progress=True)
test.sample()
test.relax()
consolidated = test.consolidate(CONFINING_STRESS)
print(f"consolidated: axial {consolidated.axial_stress / 1e6:.3f} MPa, lateral {consolidated.lateral_stress / 1e6:.3f} MPa")
creep = test.physical_time_creep()
t0 = creep.time
test.sample()
stages = []
for stress in STAGES:
    hold = creep.hold(stress, DURATION)
    rec = hold.record
    h = test.history
    stages.append({
        "stage": rec.index, "axial_stress_Pa": stress, "confining_stress_Pa": CONFINING_STRESS,
        "strain_at_end": float(h["axial_strain"][rec.last_row]),
        "instantaneous_strain": float(h["axial_strain"][rec.held_row]),
        "creep_strain": float(h["axial_strain"][rec.last_row] - h["axial_strain"][rec.held_row]),
        "lateral_stress_at_end_Pa": float(h["lateral_stress"][rec.last_row]),
        "cracks_formed": rec.cracks_after - rec.cracks_before, "creep_steps": hold.steps, "events": hold.events,
    })
    print(f"stage {rec.index}: sigma_1 {stress / 1e6:.0f} MPa, creep strain {100 * stages[-1]['creep_strain']:.4f} %, "
          f"{stages[-1]['cracks_formed']} cracks, {hold.steps} creep steps")
    if hold.failure is not None:
        print(f"creep failure in stage {hold.failure.stage} after {(hold.failure.time - t0) / 3600:.2f} h: {hold.failure.reason}")
        break
test.snapshot()
failure = hold.failure
creepdem.finish(test, results={
    "protocol": "confined multi-stage creep in physical time (python)",
    "confining_stress_Pa": CONFINING_STRESS, "stages": stages, "total_cycles": creep.total_cycles,
    "failed": failure is not None,
    "failure": None if failure is None else {"stage": failure.stage, "physical_time_s": failure.time - t0,
                                              "reason": failure.reason},
})

h = test.history
hours = (h["physical_time"] - t0) / 3600.0
fig, ax = plt.subplots(figsize=(7, 4))
ax.plot(hours, 100 * h["axial_strain"], "k-", label="axial strain")
ax.plot(hours, -100 * h["lateral_strain"], "b-", label="lateral strain (extension)")
ax.set_xlabel("time [h]")
ax.set_ylabel("strain [%]")
ax2 = ax.twinx()
ax2.step(hours, h["target_stress"] / 1e6, "r:", where="post", label="sigma_1")
ax2.set_ylabel("sigma_1 [MPa]", color="r")
ax.set_title(f"creep at sigma_3 = {CONFINING_STRESS / 1e6:g} MPa, in physical time")
ax.set_ylim(bottom=min(0.0, 100 * float(np.min(-h["lateral_strain"]))),
            top=1.5 * 100 * float(np.quantile(h["axial_strain"], 0.98)))  # the creep, not the collapse
ax.legend(loc="upper left")
ax2.legend(loc="lower right")
fig.tight_layout()
fig.savefig(OUT / "strain_time.png", dpi=120)
print(f"results in {OUT} ({np.count_nonzero(h['stage'] > 0)} rows in the stages)")
