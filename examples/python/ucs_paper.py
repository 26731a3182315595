#!/usr/bin/env python3
"""The paper's intact uniaxial compression test (Xia et al. 2021, the intact specimen of Fig. 9),
composed from creepdem's stages in Python.

The composition is the one `creepdem run examples/paper/ucs_intact.toml` runs: relax with the platens
still, then a strain ramp to post-peak; history.csv, cracks.csv and the summary's results are the
CLI's byte for byte (tests/python/test_lab_test.py checks this on a small specimen). Usage:

    python3 examples/python/ucs_paper.py [scenario.toml]     (default examples/paper/ucs_intact.toml)

Writes out/python/<name>/ (history.csv, cracks.csv, summary.json, stress_strain.png). About 5 minutes
on 2 cores for the paper's 10,000 grains.
"""

import pathlib
import sys

import _package  # noqa: F401  (finds the build's creepdem)
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import creepdem  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[2]
file = sys.argv[1] if len(sys.argv) > 1 else str(ROOT / "examples" / "paper" / "ucs_intact.toml")
scenario = creepdem.read_scenario(file)
p = scenario.protocol
if p["kind"] != "uniaxial":
    sys.exit(f"{file}: [protocol] kind = \"{p['kind']}\": this script runs a uniaxial test")
out = ROOT / "out" / "python" / scenario.name

specimen = creepdem.obtain_specimen(scenario, progress=True)
test = creepdem.LabTest(scenario, specimen, out_dir=out, progress=True,
                        columns=["axial_strain", "axial_stress", "lateral_strain", "cracks_tension", "cracks_shear",
                                 "cracks", "platen_imbalance"])
test.sample()
test.snapshot()
relaxed = test.relax(unbalanced_ratio=p["relax_ratio"], max_steps=p["relax_max_steps"])
test.sample()
ramp = test.strain_ramp(strain_rate=p["strain_rate"], ramp_steps=p["ramp_steps"], max_strain=p["max_strain"],
                        stop_fraction=p["stop_fraction"], max_steps=p["max_steps"])
test.snapshot()
results = creepdem.report_uniaxial(test, scenario, relaxed, ramp, p["strain_rate"], p["imbalance_warning"])
creepdem.finish(test, results=results)

h = test.history
fig, ax = plt.subplots(figsize=(6, 4))
ax.plot(100 * h["axial_strain"], h["axial_stress"] / 1e6, "k-", label="axial stress")
ax.set_xlabel("axial strain [%]")
ax.set_ylabel("axial stress [MPa]")
ax2 = ax.twinx()
ax2.plot(100 * h["axial_strain"], h["cracks_tension"], "r--", label="tension cracks")
ax2.plot(100 * h["axial_strain"], h["cracks_shear"], "b--", label="shear cracks")
ax2.set_ylabel("cracks [-]")
ax.set_title(f"{scenario.name}: UCS {results['ucs_Pa'] / 1e6:.3g} MPa, E50 {results['young_modulus_Pa'] / 1e9:.3g} GPa")
fig.legend(loc="upper left")
fig.tight_layout()
fig.savefig(out / "stress_strain.png", dpi=120)
print(f"{scenario.name}: UCS {results['ucs_Pa'] / 1e6:.4g} MPa at strain {100 * results['strain_at_peak']:.4g}%, "
      f"E50 {results['young_modulus_Pa'] / 1e9:.4g} GPa, nu {results['poisson_ratio']:.3f}, "
      f"cracks {results['cracks_tension']} tension / {results['cracks_shear']} shear; results in {out}")
