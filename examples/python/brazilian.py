#!/usr/bin/env python3
"""Brazilian disc test (indirect tension), composed from creepdem's stages with no C++.

A specimen made by genesis is trimmed to the largest centred disc, placed between two platens and
compressed along a diameter at a constant rate until it splits. The indirect tensile strength is
sigma_t = 2 F / (pi D t) (ISRM suggested method), F the peak platen force, D the diameter, t the
thickness. Writes out/python/brazilian/: history.csv, cracks.csv, summary.json, force_displacement.png.

Run:  python3 examples/python/brazilian.py        (after scripts/example.sh or scripts/build.sh)
"""

import pathlib

import _package  # noqa: F401  (finds the build's creepdem)
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import creepdem  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[2]
OUT = ROOT / "out" / "python" / "brazilian"

# The scenario of `creepdem run examples/brazilian_small.toml` (the small specimen of ucs_small.toml,
# bonds with cohesion = tensile strength, platens with friction: the file says why); this script
# composes the same test itself.
scenario = creepdem.read_scenario(str(ROOT / "examples" / "brazilian_small.toml"))
p = scenario.protocol
specimen = creepdem.obtain_specimen(scenario, progress=True)

# Trim to a disc of diameter 20 mm: keep the grains wholly inside it.
cx, cy = 0.5 * (specimen.x_min + specimen.x_max), 0.5 * (specimen.y_min + specimen.y_max)
radius = 0.5 * min(specimen.width, specimen.height)
specimen.keep(np.hypot(specimen.x - cx, specimen.y - cy) + specimen.radius <= radius)
specimen.fit_box()
diameter, thickness = specimen.width, specimen.thickness
print(f"disc: {len(specimen)} grains, D = {1e3 * diameter:.2f} mm")

test = creepdem.LabTest(scenario, specimen, out_dir=OUT, progress=True,
                        columns=["axial_strain", "axial_stress", "cracks_tension", "cracks_shear", "cracks"])
test.sample()
test.relax(p["relax_ratio"], p["relax_max_steps"])
test.sample()
ramp = test.strain_ramp(strain_rate=p["strain_rate"], ramp_steps=p["ramp_steps"], max_strain=p["max_strain"],
                        stop_fraction=p["stop_fraction"], max_steps=p["max_steps"])
test.snapshot()

peak_force = ramp.peak_stress * test.area  # the gauge's stress is the mean platen force over D t
sigma_t = 2.0 * peak_force / (np.pi * diameter * thickness)
counts = test.world.crack_counts()
cracks = test.world.cracks()
angles = cracks["angle_deg"]
# Splitting: the cracks of a Brazilian test run along the loaded diameter (vertical, 90 deg).
near_vertical = np.mean(np.abs(angles - 90.0) < 30.0) if len(angles) else 0.0
results = {
    "protocol": "brazilian (python)",
    "stop_reason": ramp.stop.name.lower(),
    "diameter_m": diameter,
    "peak_force_N": peak_force,
    "indirect_tensile_strength_Pa": sigma_t,
    "cracks_tension": counts["tension"],
    "cracks_shear": counts["shear"],
    "fraction_of_cracks_within_30deg_of_the_loaded_diameter": near_vertical,
}
creepdem.finish(test, results=results)

h = test.history
fig, ax = plt.subplots(figsize=(6, 4))
ax.plot(1e3 * h["axial_strain"] * test.height, h["axial_stress"] * test.area / 1e3, "k-")
ax.set_xlabel("platen displacement [mm]")
ax.set_ylabel("platen force [kN]")
ax.set_title(f"Brazilian test: sigma_t = {sigma_t / 1e6:.2f} MPa")
ax2 = ax.twinx()
ax2.plot(1e3 * h["axial_strain"] * test.height, h["cracks"], "r--")
ax2.set_ylabel("cracks [-]", color="r")
fig.tight_layout()
fig.savefig(OUT / "force_displacement.png", dpi=120)
print(f"indirect tensile strength {sigma_t / 1e6:.3f} MPa, {counts['tension']} tension / {counts['shear']} shear "
      f"cracks, {100 * near_vertical:.0f}% within 30 deg of the loaded diameter; results in {OUT}")
