"""The uniaxial loading in physical time composed from Python (PhysicalTimeCreep.strain_ramp;
docs/uniaxial-physical-time.md) on the tiny bonded specimen: the platens move by exactly the rate times
the physical time (the axial strain is rate x time to rounding), the stress rises step by step before
the peak, max_steps counts loading steps, and a bad argument is refused naming it. (That it agrees with
the explicit test and that a slow test is softer is tested in C++: test_uniaxial_physical_time.cpp.)"""

import numpy as np
import pytest

import creepdem
from conftest import tiny_rock

COLUMNS = ["physical_time", "axial_strain", "axial_stress", "cracks"]


def test_physical_time_ramp_moves_at_the_rate(tmp_path, specimen_dir):
    sc = creepdem.scenario_from_dict(tiny_rock(specimen_dir / "tiny.csv"))
    sp = creepdem.obtain_specimen(sc)
    test = creepdem.LabTest(sc, sp, out_dir=tmp_path / "physical", columns=COLUMNS)
    test.relax()
    solver = test.physical_time_creep()
    t0 = solver.time
    test.sample()
    rate = 6.67e-6  # 0.04 mm/min over 100 mm
    seen = []
    ramp = solver.strain_ramp(strain_rate=rate, max_steps=20, strain_increment=1e-4, on_sample=seen.append)
    assert ramp.stop == creepdem.RampStop.STEP_LIMIT
    assert ramp.steps == 20
    h = test.history
    rows = slice(ramp.first_row + 1, ramp.last_row + 1)
    # The observer saw each loading step's row, with the physical clock and the peak so far.
    assert [s["physical_time"] for s in seen] == list(h["physical_time"][rows])
    assert all(s["new_peak"] for s in seen) and seen[-1]["peak_stress"] == ramp.peak_stress
    strain = h["axial_strain"][rows] - h["axial_strain"][ramp.first_row]
    elapsed = h["physical_time"][rows] - t0
    assert len(strain) == 20
    # Each step moves both platens by rate H0 / 2 x h: the strain is rate x time, to rounding.
    np.testing.assert_allclose(strain, rate * elapsed, rtol=1e-9, atol=1e-15)
    assert solver.time - t0 == pytest.approx(elapsed[-1], rel=1e-12)
    assert elapsed[-1] == pytest.approx(20 * 1e-4 / rate, rel=1e-9)  # no bond near failure: full steps
    assert np.all(np.diff(h["axial_stress"][rows]) > 0.0)  # elastic, before the peak
    with pytest.raises(creepdem.InputError, match="strain_increment"):
        solver.strain_ramp(strain_rate=rate, strain_increment=0.5)


def test_a_physical_time_hold_calls_its_observer_at_each_row_and_creeps(tmp_path, specimen_dir):
    # The tiny specimen with the Burger's Bonded Model (creep group R >= 0.45 mm, Table 7's Burgers
    # contacts): a 2 MPa hold of 2 h in physical time. Under a constant load the specimen creeps, so the
    # strain never falls from row to row of the hold.
    d = tiny_rock(specimen_dir / "tiny.csv")
    d["contacts"].update({"creep_group_radius": 0.45e-3, "creep_contacts": "either",
                          "creep": {"model": "burgers", "kelvin_modulus": 0.1e9, "kelvin_viscosity": 2.16e11,
                                    "maxwell_modulus": 0.1e9, "maxwell_viscosity": 2.16e12, "friction": 0.5}})
    sc = creepdem.scenario_from_dict(d)
    test = creepdem.LabTest(sc, creepdem.obtain_specimen(sc), out_dir=tmp_path, columns=COLUMNS)
    assert test.creep_contacts > 0
    test.relax()
    solver = test.physical_time_creep()
    test.sample()
    seen = []
    held = solver.hold(stress=2e6, duration=7200.0, on_sample=seen.append)
    assert held.stop == creepdem.HoldStop.DONE
    h = test.history
    rows = slice(held.record.first_row + 1, held.record.last_row + 1)
    assert [s["physical_time"] for s in seen] == list(h["physical_time"][rows])
    creep = [s["axial_strain"] for s in seen if s["physical_time"] > seen[0]["physical_time"]]
    assert len(creep) >= 3 and np.all(np.diff(creep) >= 0.0) and creep[-1] > creep[0]
    assert seen[-1]["physical_time"] == pytest.approx(solver.time)
