"""Per-particle forces (World.fx, fy, moment): the unbalanced force of the last step, the one the law
of motion integrated. Checked against the linear spring's closed form, against the velocity update it
caused, and against Newton's third law over a loaded specimen and its platens."""

import numpy as np
import pytest

import creepdem
from conftest import tiny_rock


def two_disks(gravity_y=0.0):
    # Two disks overlapping by 0.1 mm along x, at rest, no local damping, fixed dt.
    sc = creepdem.scenario_from_dict({
        "name": "two_disks",
        "simulation": {"gravity": [0.0, gravity_y], "timestep": 1e-6, "threads": 1, "local_damping": 0.0},
        "box": {"width": 1.0, "height": 1.0},
        "particles": {"generator": "random", "count": 1, "radius_min": 0.01, "radius_max": 0.01, "density": 2600.0,
                      "region": [0.1, 0.1, 0.9, 0.9]},  # not placed: the two disks are added below
        "contacts": {
            "ball_ball": {"model": "linear", "normal_stiffness": 1e6, "shear_stiffness": 5e5, "friction": 0.5},
            "ball_wall": {"model": "linear", "normal_stiffness": 1e6, "shear_stiffness": 5e5, "friction": 0.5},
        },
        "protocol": {"kind": "settle", "max_steps": 10},
    })
    world = creepdem.World(sc, place_particles=False)
    world.add_particle(0.5, 0.5, 0.01, 2600.0)
    world.add_particle(0.5 + 0.02 - 1e-4, 0.5, 0.01, 2600.0)
    return world


def test_a_linear_contact_gives_each_disk_kn_times_the_overlap():
    world = two_disks()
    assert np.all(world.fx == 0.0)  # before the first step
    world.step()
    kn, overlap = 1e6, 1e-4
    assert world.fx[1] == pytest.approx(kn * overlap, rel=1e-9)   # pushed along +x, away from disk 0
    assert world.fx[0] == -world.fx[1]                               # action and reaction, to the bit
    assert np.all(world.fy == 0.0) and np.all(world.moment == 0.0)  # central force, no shear, no spin
    # The force is the one the leapfrog integrated: v = dt F / m from rest, no damping.
    dt = 1e-6
    assert world.vx[1] == pytest.approx(dt * world.fx[1] * world.inv_mass[1], rel=1e-15)
    with pytest.raises(ValueError):
        world.fx[0] = 1.0  # read-only: the engine writes it


def test_gravity_is_part_of_the_unbalanced_force():
    world = two_disks(gravity_y=-9.81)
    world.step()
    m = 1.0 / world.inv_mass
    assert world.fy == pytest.approx(-9.81 * m, rel=1e-12)


def test_the_grains_and_the_platens_balance_their_forces(tmp_path, specimen_dir):
    # Newton's third law through the slots: every contact adds +f to one body and -f to the other, the
    # platens take the grains' push back, so the sum over grains and walls vanishes to rounding.
    d = tiny_rock(specimen_dir / "tiny.csv")
    sc = creepdem.scenario_from_dict(d)
    test = creepdem.LabTest(sc, creepdem.obtain_specimen(sc), out_dir=tmp_path, columns=["axial_stress"])
    test.relax()
    test.strain_ramp(strain_rate=0.5, max_strain=0.002, stop_fraction=0.0)
    w = test.world
    walls_x = sum(wall.force[0] for wall in w.walls)
    walls_y = sum(wall.force[1] for wall in w.walls)
    scale = np.abs(w.fy).sum()
    assert scale > 0.0
    assert abs(w.fx.sum() + walls_x) < 1e-12 * scale  # a wall's force is the grains' push on it: -(its push on them)
    assert abs(w.fy.sum() + walls_y) < 1e-12 * scale
    # The platens' forces are those the grains next to them feel, in sum: the top platen carries the load.
    top = w.walls[test.top].force[1]
    assert top == pytest.approx(test.gauges()["top_force"], rel=1e-12)
