"""kind = "brazilian" in a scenario runs the composition a Python user writes (trim to a disc, relax,
strain ramp): the same indirect tensile strength to the bit, and sigma_t = 2F/(pi D t) in the summary."""

import json
import math

import creepdem
from conftest import tiny_rock


def test_cli_brazilian_equals_the_python_composition(tmp_path, specimen_dir):
    d = tiny_rock(specimen_dir / "tiny.csv", kind="brazilian")
    d["contacts"]["ball_wall"]["friction"] = 0.5
    sc = creepdem.scenario_from_dict(d)
    assert creepdem.run_scenario(sc, out_dir=tmp_path / "cli", pictures=False) == 0
    r = json.loads((tmp_path / "cli" / "summary.json").read_text())["results"]
    assert r["stop_reason"] == "post_peak"
    sigma_t = r["indirect_tensile_strength_Pa"]
    assert sigma_t == 2.0 * r["peak_force_N"] / (math.pi * r["disc_diameter_m"] * 1.0)

    disc = creepdem.obtain_specimen(sc).trimmed_to_disc()
    assert len(disc) == r["disc_grains"]
    test = creepdem.LabTest(sc, disc, out_dir=tmp_path / "py",
                            columns=["axial_strain", "axial_stress", "cracks_tension", "cracks_shear", "cracks"])
    test.sample()
    test.snapshot()
    p = sc.protocol
    test.relax(p["relax_ratio"], p["relax_max_steps"])
    test.sample()
    ramp = test.strain_ramp(p["strain_rate"], p["ramp_steps"], p["max_strain"], p["stop_fraction"], p["max_steps"])
    assert 2.0 * ramp.peak_stress * test.area / (math.pi * disc.width * disc.thickness) == sigma_t
    assert r["cracks_tension"] > r["cracks_shear"]
