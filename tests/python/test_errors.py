"""Errors arrive as the right exception, with the key in the message."""

import pytest

import creepdem


def settle_dict(**simulation):
    return {
        "name": "bad",
        "simulation": simulation,
        "box": {"width": 1.0, "height": 1.0},
        "particles": {"generator": "random", "count": 3, "radius_min": 0.01, "radius_max": 0.01, "density": 2600.0,
                      "region": [0.1, 0.1, 0.9, 0.9]},
        "contacts": {"ball_ball": {"model": "linear", "effective_modulus": 1e7},
                     "ball_wall": {"model": "linear", "effective_modulus": 1e7}},
        "protocol": {"kind": "settle", "max_steps": 10},
    }


def test_input_error_is_a_value_error_and_names_the_key():
    assert issubclass(creepdem.InputError, ValueError)
    assert issubclass(creepdem.SimulationError, RuntimeError)
    creepdem.scenario_from_dict(settle_dict(local_damping=0.5))  # the control: valid
    with pytest.raises(creepdem.InputError, match=r"\[simulation\] local_damping"):
        creepdem.scenario_from_dict(settle_dict(local_damping=1.5))


def test_unknown_key_missing_table_and_missing_file():
    with pytest.raises(creepdem.InputError, match="frobnicate"):
        creepdem.scenario_from_dict(settle_dict(frobnicate=1))
    with pytest.raises(creepdem.InputError, match="simulation"):
        creepdem.scenario_from_dict({"name": "x"})
    with pytest.raises(ValueError, match="no_such_file.toml"):
        creepdem.read_scenario("no_such_file.toml")


def test_bad_stage_input_and_bad_mask(tmp_path):
    from conftest import tiny_rock
    sc = creepdem.scenario_from_dict(tiny_rock(tmp_path / "tiny.csv"))
    sp = creepdem.obtain_specimen(sc)
    with pytest.raises(creepdem.InputError, match="one entry per grain"):
        sp.keep([True, False])
    test = creepdem.LabTest(sc, sp, out_dir=tmp_path / "out")
    with pytest.raises(creepdem.InputError, match="strain_rate"):
        test.strain_ramp(strain_rate=-1.0)


def test_analytic_input_is_checked():
    import numpy as np
    with pytest.raises(creepdem.InputError):
        creepdem.analytic.burgers_creep_strain(np.zeros(3), E1=-1.0, eta1=1.0, E2=1.0, eta2=1.0, stress=1.0)
