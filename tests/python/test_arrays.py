"""Particle arrays are views of the engine's storage: a write through an allowed view is what the
engine integrates, and views that would break an invariant are read-only."""

import numpy as np
import pytest

import creepdem


def free_disks_scenario():
    # Three disks far apart in a large box, no gravity: no force acts on them.
    return creepdem.scenario_from_dict({
        "name": "free_disks",
        "simulation": {"gravity": [0.0, 0.0], "timestep": 1e-4, "threads": 1},
        "box": {"width": 1.0, "height": 1.0},
        "particles": {"generator": "random", "count": 3, "radius_min": 0.01, "radius_max": 0.01, "density": 2600.0,
                      "region": [0.1, 0.1, 0.9, 0.9]},
        "contacts": {
            "ball_ball": {"model": "linear", "effective_modulus": 1e7, "stiffness_ratio": 1.5, "friction": 0.5},
            "ball_wall": {"model": "linear", "effective_modulus": 1e7, "stiffness_ratio": 1.5, "friction": 0.5},
        },
        "protocol": {"kind": "settle", "max_steps": 10},
    })


def test_velocity_written_through_the_view_moves_the_disk():
    world = creepdem.World(free_disks_scenario())
    assert len(world) == 3
    vx = world.vx  # a view, no copy
    x0 = world.x.copy()
    vx[1] = 0.5
    assert world.vx[1] == 0.5  # a fresh view sees the write
    world.run(10)
    # No force: the leapfrog moves a free disk by v dt per step exactly (fixed dt = 1e-4 s).
    assert world.x[1] == pytest.approx(x0[1] + 10 * 0.5 * 1e-4, rel=1e-12)
    assert world.x[0] == x0[0]
    assert world.step_count == 10
    assert world.time == pytest.approx(1e-3, rel=1e-12)


def test_views_alias_without_copy_and_protect_invariants():
    world = creepdem.World(free_disks_scenario())
    a, b = world.x, world.x
    assert np.shares_memory(a, b)
    with pytest.raises(ValueError):
        world.x[0] = 1.0  # positions: the contact search relies on them
    with pytest.raises(ValueError):
        world.radius[0] = 1.0
    world.group[2] = 7  # groups may be written
    assert world.group[2] == 7


def test_walls_are_live_objects():
    world = creepdem.World(free_disks_scenario())
    names = [w.name for w in world.walls]
    assert names == ["bottom", "right", "top", "left"]
    top = world.walls[2]
    top.velocity = (0.0, -0.1)
    world.run(10)
    assert world.walls[2].displacement[1] == pytest.approx(-0.1 * 1e-3, rel=1e-12)
