"""A Burgers contact through the API: one disk on a fixed disk, pushed by a constant body force (gravity
acts on the free disk only), creeps along the closed-form Burgers curve in force units (E -> K,
eta -> C, stress -> F). Contact constants Kk = Km = 1e8 N/m, Ck = 1e6 N s/m (tau_K = 10 ms),
Cm = 1e7 N s/m, F = 10 N, over 5 tau_K with local damping 0.7. The tolerance is the engine test's
(tests/engine/test_burgers_world.cpp): 1e-3 of u(t_end) after tau_K/2 -- the disk's inertia (it must
pick up the creep velocity) and the damped oscillation this excites, measured there at 7.4e-4."""

import math

import numpy as np

import creepdem

R, RHO, F = 1e-3, 2600.0, 10.0
KK, CK, KM, CM = 1e8, 1e6, 1e8, 1e7


def test_two_disk_normal_creep_matches_the_closed_form():
    mass = RHO * math.pi * R * R * 1.0
    constants = {f"{d}_{k}": v for d in ("normal", "shear")
                 for k, v in (("kelvin_stiffness", KK), ("kelvin_viscosity", CK),
                              ("maxwell_stiffness", KM), ("maxwell_viscosity", CM))}
    sc = creepdem.scenario_from_dict({
        "name": "two_disks",
        "simulation": {"gravity": [0.0, -F / mass], "local_damping": 0.7, "threads": 1},
        "particles": {"generator": "random", "count": 1, "radius_min": R, "radius_max": R, "density": RHO,
                      "region": [0.0, 0.0, 1.0, 1.0]},
        "contacts": {"ball_ball": dict(model="burgers", **constants),
                     "ball_wall": {"model": "linear", "effective_modulus": 1e7}},
        "protocol": {"kind": "settle", "max_steps": 1},
    })
    world = creepdem.World(sc, place_particles=False)
    world.add_particle(0.0, 0.0, R, RHO)
    world.add_particle(0.0, 2 * R - F / KM, R, RHO)  # starts at the elastic overlap F/Km
    world.fix(0)
    world.fix_rotation(1)
    world.step()
    t_end = 5 * CK / KK
    scale = creepdem.analytic.burgers_creep_strain(np.array([t_end]), KK, CK, KM, CM, F)[0]
    times, overlaps = [], []

    def record(w):
        times.append(w.time)
        overlaps.append(2 * R - math.hypot(w.x[1] - w.x[0], w.y[1] - w.y[0]))

    steps = int(t_end / world.timestep())
    world.run(steps, every=50, callback=record)
    t = np.array(times)
    expected = creepdem.analytic.burgers_creep_strain(t, KK, CK, KM, CM, F)
    late = t >= 0.5 * CK / KK
    error = np.max(np.abs(np.array(overlaps)[late] - expected[late])) / scale
    assert error < 1e-3
    c = world.contacts()
    assert creepdem.model_names()[c["model"][0]] == "burgers"
    assert abs(c["fn"][0] - F) < 2e-3 * F
