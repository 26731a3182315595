"""Tests composed from stages in Python: the uniaxial test composed as the CLI composes it writes the
same history.csv and cracks.csv byte for byte; a specimen trimmed to a disc and loaded between two
platens (a Brazilian test) gives a finite, positive and reproducible indirect tensile strength."""

import json

import numpy as np
import pytest

import creepdem
from conftest import tiny_rock

UNIAXIAL_COLUMNS = ["axial_strain", "axial_stress", "lateral_strain", "cracks_tension", "cracks_shear", "cracks",
                    "platen_imbalance"]


def test_uniaxial_composed_in_python_matches_the_cli_byte_for_byte(tmp_path, specimen_dir):
    d = tiny_rock(specimen_dir / "tiny.csv")
    d["protocol"]["max_strain"] = 0.004  # a short loading: the stages, not the peak, are under test
    sc = creepdem.scenario_from_dict(d)
    assert creepdem.run_scenario(sc, out_dir=tmp_path / "cli", pictures=False) == 0

    sp = creepdem.obtain_specimen(sc)
    test = creepdem.LabTest(sc, sp, out_dir=tmp_path / "py", columns=UNIAXIAL_COLUMNS)
    test.sample()
    test.snapshot()
    relaxed = test.relax(unbalanced_ratio=1e-3, max_steps=20000)
    assert relaxed.stop == creepdem.RelaxStop.EQUILIBRIUM
    test.sample()
    seen = []  # an observer sees every sample of the ramp and changes nothing (the bytes below)
    ramp = test.strain_ramp(strain_rate=0.5, ramp_steps=2000, max_strain=0.004, stop_fraction=0.7,
                            on_sample=lambda sample: seen.append(sample))
    assert ramp.stop == creepdem.RampStop.MAX_STRAIN
    # One call per sample of the loop; the ramp's closing row (after the stop) is not observed.
    assert len(seen) == ramp.last_row - ramp.first_row - 1
    assert seen[-1]["axial_strain"] >= 0.004 and max(s["axial_stress"] for s in seen) == ramp.peak_stress
    test.snapshot()
    p = sc.protocol
    results = creepdem.report_uniaxial(test, sc, relaxed, ramp, p["strain_rate"], p["imbalance_warning"])
    creepdem.finish(test, results=results)
    for name in ("history.csv", "cracks.csv"):
        assert (tmp_path / "py" / name).read_bytes() == (tmp_path / "cli" / name).read_bytes(), name
    # The summary's results, as JSON text: the same bytes (wall-clock figures live outside "results").
    cli = json.loads((tmp_path / "cli" / "summary.json").read_text())["results"]
    py = json.loads((tmp_path / "py" / "summary.json").read_text())["results"]
    assert json.dumps(py, sort_keys=True) == json.dumps(cli, sort_keys=True)
    assert py["ucs_Pa"] == ramp.peak_stress
    h = test.history
    assert h["axial_strain"][-1] >= 0.004
    assert np.all(np.diff(h["step"]) >= 0)


def brazilian_strength(sc, sp, out_dir):
    # Trim the rectangle to the largest centred disc and put the platens on its top and bottom.
    cx, cy = 0.5 * (sp.x_min + sp.x_max), 0.5 * (sp.y_min + sp.y_max)
    radius = 0.5 * min(sp.width, sp.height)
    sp.keep(np.hypot(sp.x - cx, sp.y - cy) + sp.radius <= radius)
    sp.fit_box()
    diameter = sp.width
    test = creepdem.LabTest(sc, sp, out_dir=out_dir, columns=UNIAXIAL_COLUMNS)
    test.relax()
    test.sample()
    ramp = test.strain_ramp(strain_rate=0.5, ramp_steps=1000, max_strain=0.05, stop_fraction=0.7)
    assert ramp.stop == creepdem.RampStop.POST_PEAK
    peak_force = ramp.peak_stress * test.area  # the gauge's stress is the mean platen force / (D t)
    counts = test.world.crack_counts()
    assert counts["tension"] > counts["shear"]  # the disc splits in tension
    return 2.0 * peak_force / (np.pi * diameter * sp.thickness)  # sigma_t = 2F/(pi D t)


def test_brazilian_disc_strength_is_finite_positive_and_reproducible(tmp_path, specimen_dir):
    d = tiny_rock(specimen_dir / "tiny.csv")
    d["contacts"]["ball_wall"]["friction"] = 0.5  # a disc between frictionless platens slides out sideways
    sc = creepdem.scenario_from_dict(d)
    first = brazilian_strength(sc, creepdem.obtain_specimen(sc), tmp_path / "a")
    again = brazilian_strength(sc, creepdem.obtain_specimen(sc), tmp_path / "b")
    assert np.isfinite(first) and first > 0.0
    assert first == again  # deterministic: the same bits
    # A bonded disc fails in indirect tension below the bonds' tensile strength (30 MPa).
    assert first < 30e6


def test_every_stage_calls_its_observer_once_per_history_row(tmp_path, specimen_dir):
    d = tiny_rock(specimen_dir / "tiny.csv")
    sc = creepdem.scenario_from_dict(d)
    test = creepdem.LabTest(sc, creepdem.obtain_specimen(sc), out_dir=tmp_path, columns=UNIAXIAL_COLUMNS)

    def observed(stage, **kwargs):
        seen = []
        before = len(test.history["step"])
        result = stage(on_sample=seen.append, **kwargs)
        h = test.history
        rows = len(h["step"]) - before
        # Every row the stage added was seen, in order, with its values and the live gauges.
        assert len(seen) == rows > 0, stage.__name__
        for k, sample in enumerate(seen):
            assert sample["step"] == h["step"][before + k]
            assert sample["axial_stress"] == h["axial_stress"][before + k]
            assert sample["cracks"] == h["cracks"][before + k]
        return result, seen

    test.relax()  # adds no row, so it takes no observer
    test.sample()
    # (the ramp's observer sees its periodic samples with the peak: tested above)
    test.strain_ramp(strain_rate=0.5, max_strain=0.002, stop_fraction=0.0)
    _, held = observed(test.strain_hold, duration=2e-3)
    assert held[-1]["axial_stress"] <= held[0]["axial_stress"] * 1.01  # a strain hold does not load
    unloaded, seen = observed(test.unload, strain_rate=0.5, to_stress=1e6)
    assert seen[-1]["axial_stress"] == unloaded.stress_at_end
    observed(test.stress_hold, stress=2e6, duration=2e-3)


def test_an_exception_in_an_observer_stops_the_stage_and_leaves_the_test_usable(tmp_path, specimen_dir):
    d = tiny_rock(specimen_dir / "tiny.csv")
    sc = creepdem.scenario_from_dict(d)
    test = creepdem.LabTest(sc, creepdem.obtain_specimen(sc), out_dir=tmp_path, columns=UNIAXIAL_COLUMNS)
    test.relax()

    class Enough(Exception):
        pass

    def stop_at_third(sample, calls=[]):
        calls.append(sample["step"])
        if len(calls) == 3:
            raise Enough(sample["step"])

    with pytest.raises(Enough):
        test.strain_hold(duration=1.0, on_sample=stop_at_third)
    step = test.world.step_count
    test.sample()  # the test goes on, and the observer is gone
    test.strain_hold(duration=1e-4)
    assert test.world.step_count > step
