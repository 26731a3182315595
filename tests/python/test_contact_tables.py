"""Contacts per model with their named state: the bonds are those the test installed, a parallel bond's
total force is its linear part plus its bond part, every creep contact touches the creep group, and a
compressed specimen's bonds and creep contacts carry compression on average."""

import numpy as np
import pytest

import creepdem
from conftest import tiny_rock


def test_bond_and_creep_tables(tmp_path, specimen_dir):
    d = tiny_rock(specimen_dir / "tiny.csv")
    d["contacts"]["creep_group_radius"] = 0.48e-3
    d["contacts"]["creep"] = {"model": "burgers", "kelvin_modulus": 0.1e9, "kelvin_viscosity": 2.16e11,
                              "maxwell_modulus": 0.1e9, "maxwell_viscosity": 2.16e12, "friction": 0.5}
    sc = creepdem.scenario_from_dict(d)
    test = creepdem.LabTest(sc, creepdem.obtain_specimen(sc), out_dir=tmp_path)
    test.relax()
    test.strain_ramp(strain_rate=0.5, ramp_steps=500, max_strain=1e-3, stop_fraction=0.0)
    world = test.world
    bonds = world.contact_table("parallel_bond")
    assert world.crack_counts()["total"] == 0
    assert int(bonds["bonded"].sum()) == test.bonds
    assert np.array_equal(bonds["fn"], bonds["linear_fn"] + bonds["bond_fn"])  # fn = linear + bond, as summed
    bonded = bonds["bonded"] == 1.0
    assert bonds["bond_fn"][bonded].mean() > 0.0  # compression > 0
    assert np.all(bonds["tensile_strength"][bonded] == 30e6)
    creep = world.contact_table("burgers")
    assert len(creep["i"]) > 0 and test.creep_contacts > 0
    assert np.all(creep["j"] > creep["i"])
    # The Burger's Bonded Model rule "either": a creep contact touches a grain of the creep group (2).
    group = world.group
    assert np.all((group[creep["i"]] == 2) | (group[creep["j"]] == 2))
    # The Maxwell spring carries the network force: compression on average in a compressed specimen.
    assert creep["normal_force"][creep["active"] == 1.0].mean() > 0.0
    walls = world.contact_table("linear", walls=True)
    assert set(np.unique(walls["j"])) <= {test.top, test.bottom}
    with pytest.raises(creepdem.InputError, match="no contact model 'bond'"):
        world.contact_table("bond")
    # The CLI's pictures of the same world, from Python.
    files = creepdem.write_pictures(world, tmp_path / "pictures", "mid_run", "tiny rock at 0.1 % strain")
    assert files and all((tmp_path / "pictures" / f).stat().st_size > 1000 for f in files)
