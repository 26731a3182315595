"""creepdem.lab from Python: a noise-free Burgers creep curve (the closed form) is fitted back to the
parameters that made it, two stages at once by superposition; bad arrays are refused naming the index."""

import numpy as np
import pytest

import creepdem

E1, ETA1, E2, ETA2 = 8e9, 3e14, 2.5e9, 4e16  # Pa, Pa s: a soft rock's Burgers constants


def two_stage_curve():
    # 4 MPa for 24 h, then 8 MPa for 24 h, sampled every 15 min. A stage's load step is at its first row
    # (docs/calibration.md), so the curve is the superposition of two 4 MPa steps at those times.
    day = 86400.0
    t = np.arange(0, 192) * 900.0
    stress = np.where(t <= day, 4e6, 8e6)
    a = creepdem.analytic
    strain = a.burgers_creep_strain(t, E1, ETA1, E2, ETA2, 4e6)
    after = t > day
    strain[after] += a.burgers_creep_strain(t[after] - t[after][0], E1, ETA1, E2, ETA2, 4e6)
    return t, stress, strain


def test_a_closed_form_curve_is_fitted_back_to_its_parameters():
    t, stress, strain = two_stage_curve()
    fit = creepdem.lab.fit_creep(t, stress, strain, model="burgers")
    assert [s["number"] for s in fit["stages"]] == [1, 2]
    assert fit["stages"][1]["stress"] == pytest.approx(8e6)
    p = fit["parameters"]
    # Noise-free data: the least-squares optimum is the generating set, up to the solver's tolerance.
    for name, true in (("E1", E1), ("eta1", ETA1), ("E2", E2), ("eta2", ETA2)):
        assert p[name] == pytest.approx(true, rel=1e-4), name
    assert fit["errors"]["max_absolute"] < 1e-6 * strain.max()
    assert fit["model_strain"] == pytest.approx(strain, rel=1e-5)
    assert fit["units"]["eta1"] == "Pa*s"


def test_bad_arrays_are_refused_with_the_index():
    t, stress, strain = two_stage_curve()
    with pytest.raises(creepdem.InputError, match="one length"):
        creepdem.lab.fit_creep(t, stress[:-1], strain)
    t[10] = t[9]
    with pytest.raises(creepdem.InputError, match=r"time\[10\].*increasing"):
        creepdem.lab.fit_creep(t, stress, strain)
    t, stress, strain = two_stage_curve()
    strain[3] = np.nan
    with pytest.raises(creepdem.InputError, match=r"strain\[3\]"):
        creepdem.lab.fit_creep(t, stress, strain)
    with pytest.raises(creepdem.InputError, match="model"):
        creepdem.lab.fit_creep(*two_stage_curve(), model="maxwell")
