"""A confining stress held by the side walls' servo: consolidation reaches the isotropic state, the
servo holds the lateral stress through a triaxial loading, and the confined specimen is stronger than
the unconfined one (Mohr-Coulomb: sigma_1 at failure grows with sigma_3)."""

import numpy as np
import pytest

import creepdem
from conftest import tiny_rock

COLUMNS = ["axial_strain", "axial_stress", "lateral_stress", "cracks"]


def peak_stress(sc, confining_stress, out_dir):
    sp = creepdem.obtain_specimen(sc)
    test = creepdem.LabTest(sc, sp, out_dir=out_dir, columns=COLUMNS, side_walls=confining_stress > 0)
    test.relax()
    if confining_stress > 0:
        c = test.consolidate(confining_stress)
        assert c.stop == creepdem.ConsolidateStop.CONSOLIDATED
        # Both within the stage's 2 % tolerance of the isotropic target.
        assert c.axial_stress == pytest.approx(confining_stress, rel=0.02)
        assert c.lateral_stress == pytest.approx(confining_stress, rel=0.02)
    test.sample()
    ramp = test.strain_ramp(strain_rate=1.0, ramp_steps=1000, max_strain=0.03, stop_fraction=0.8)
    h = test.history
    if confining_stress > 0:
        # The servo holds sigma_3 while the specimen bulges: within 10 % up to the peak (a sample lags the
        # wall by the servo's response time, ~1/alpha steps, while the lateral strain grows).
        rows = slice(ramp.first_row + 1, ramp.first_row + 1 + int(np.argmax(h["axial_stress"][ramp.first_row + 1:])))
        assert np.all(np.abs(h["lateral_stress"][rows] / confining_stress - 1.0) < 0.1)
    else:
        assert np.all(h["lateral_stress"] == 0.0)
    return ramp.peak_stress


def test_confined_specimen_is_stronger(tmp_path, specimen_dir):
    sc = creepdem.scenario_from_dict(tiny_rock(specimen_dir / "tiny.csv"))
    unconfined = peak_stress(sc, 0.0, tmp_path / "ucs")
    confined = peak_stress(sc, 2e6, tmp_path / "triaxial")
    # sigma_1 at failure exceeds the UCS by more than sigma_3 itself for any friction angle > 0.
    assert confined > unconfined + 2e6


def test_confinement_needs_side_walls(tmp_path, specimen_dir):
    sc = creepdem.scenario_from_dict(tiny_rock(specimen_dir / "tiny.csv"))
    test = creepdem.LabTest(sc, creepdem.obtain_specimen(sc), out_dir=tmp_path)
    with pytest.raises(creepdem.InputError, match="side walls"):
        test.set_confinement(1e6)


def test_a_lateral_unloading_path_and_the_release_of_the_side_walls(tmp_path, specimen_dir):
    # sigma_1 held by the platen's servo while sigma_3 is lowered between holds (a stress path of the
    # excavation kind), then the side walls released: they stop where they are.
    sc = creepdem.scenario_from_dict(tiny_rock(specimen_dir / "tiny.csv"))
    test = creepdem.LabTest(sc, creepdem.obtain_specimen(sc), out_dir=tmp_path, columns=COLUMNS, side_walls=True)
    test.relax()
    test.sample()
    seen = []
    consolidated = test.consolidate(2e6, on_sample=seen.append)
    assert len(seen) == consolidated.last_row - consolidated.first_row > 0  # each of its rows observed
    assert seen[-1]["lateral_stress"] == pytest.approx(consolidated.lateral_stress)
    test.stress_hold(stress=4e6, duration=2e-3)
    test.set_confinement(1e6)
    held = test.stress_hold(stress=4e6, duration=4e-3)
    assert held.stop == creepdem.HoldStop.DONE
    assert test.lateral_stress == pytest.approx(1e6, rel=0.1)
    assert test.gauges()["axial_stress"] == pytest.approx(4e6, rel=0.05)
    test.release_confinement()
    sides = [w for k, w in enumerate(test.world.walls) if k not in (test.top, test.bottom)]
    before = [w.displacement for w in sides]
    test.strain_hold(duration=1e-3)
    assert [w.displacement for w in sides] == before
    assert all(w.velocity == (0.0, 0.0) for w in sides)
