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
