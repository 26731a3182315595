"""Ctrl-C during a long run stops it at a step boundary with KeyboardInterrupt, and the world stays
usable: a child process runs a script, gets SIGINT, and reports what it saw."""

import os
import pathlib
import signal
import subprocess
import sys
import textwrap
import time

SCRIPT = textwrap.dedent("""
    import sys
    sys.path.insert(0, sys.argv[1])
    import creepdem
    sc = creepdem.scenario_from_dict({
        "name": "interrupt",
        "simulation": {"gravity": [0.0, -9.81], "threads": 1},
        "box": {"width": 0.05, "height": 0.1},
        "particles": {"generator": "random", "count": 300, "radius_min": 0.5e-3, "radius_max": 1e-3,
                      "density": 2600.0, "region": [0.0, 0.0, 0.05, 0.1]},
        "contacts": {"ball_ball": {"model": "linear", "effective_modulus": 1e7},
                     "ball_wall": {"model": "linear", "effective_modulus": 1e7}},
        "protocol": {"kind": "settle", "max_steps": 10},
    })
    world = creepdem.World(sc)
    print("started", flush=True)
    try:
        world.run(10**12)
        print("not interrupted", flush=True)
    except KeyboardInterrupt:
        n = world.step_count
        world.run(5)
        print(f"interrupted {n} {world.step_count - n}", flush=True)
""")


def package_dir():
    """Where the child finds the package: the build ctest names, else this checkout's release build."""
    return os.environ.get("CREEPDEM_PYTHON_PATH",
                          str(pathlib.Path(__file__).resolve().parents[2] / "build" / "release" / "python"))


STAGE_SCRIPT = textwrap.dedent("""
    import json, pathlib, sys
    sys.path.insert(0, sys.argv[1])
    sys.path.insert(0, sys.argv[2])
    import creepdem
    from conftest import tiny_rock
    out = pathlib.Path(sys.argv[3])
    sc = creepdem.scenario_from_dict(tiny_rock(out / "tiny.csv"))
    test = creepdem.LabTest(sc, creepdem.obtain_specimen(sc), out_dir=out / "run")
    test.relax()
    test.sample()
    print("started", flush=True)
    try:
        test.strain_ramp(strain_rate=1e-6, max_strain=0.5, stop_fraction=0.0)  # would run for days
        print("not interrupted", flush=True)
    except KeyboardInterrupt:
        creepdem.finish(test, status="stopped", results={"interrupted_at_step": test.world.step_count})
        rows = len(test.history["step"])
        print(f"interrupted {rows}", flush=True)
""")


def test_sigint_stops_a_stage_at_a_sample_and_the_outputs_are_complete(tmp_path):
    script = tmp_path / "long_stage.py"
    script.write_text(STAGE_SCRIPT)
    package = package_dir()
    here = str(pathlib.Path(__file__).resolve().parent)
    child = subprocess.Popen([sys.executable, str(script), package, here, str(tmp_path)], stdout=subprocess.PIPE, text=True)
    assert child.stdout.readline().strip() == "started"
    time.sleep(1.0)
    child.send_signal(signal.SIGINT)
    out, _ = child.communicate(timeout=120)
    assert child.returncode == 0
    words = out.split()
    assert words[0] == "interrupted", out
    rows = int(words[1])
    # history.csv holds every row sampled before the interrupt, summary.json says it stopped.
    csv_rows = (tmp_path / "run" / "history.csv").read_text().strip().split("\n")
    assert len(csv_rows) == rows + 1
    import json
    summary = json.loads((tmp_path / "run" / "summary.json").read_text())
    assert summary["status"] == "stopped"
    assert summary["results"]["interrupted_at_step"] == summary["steps"]


def test_sigint_stops_run_at_a_step_boundary_and_the_world_goes_on(tmp_path):
    script = tmp_path / "long_run.py"
    script.write_text(SCRIPT)
    package = package_dir()
    child = subprocess.Popen([sys.executable, str(script), package], stdout=subprocess.PIPE, text=True)
    assert child.stdout.readline().strip() == "started"
    time.sleep(1.0)
    child.send_signal(signal.SIGINT)
    out, _ = child.communicate(timeout=60)
    assert child.returncode == 0
    words = out.split()
    assert words[0] == "interrupted", out
    assert int(words[1]) > 0
    assert int(words[2]) == 5


GENESIS_SCRIPT = textwrap.dedent("""
    import pathlib, sys
    sys.path.insert(0, sys.argv[1])
    sys.path.insert(0, sys.argv[2])
    import creepdem
    from conftest import tiny_rock
    out = pathlib.Path(sys.argv[3])
    rock = tiny_rock(out / "big.csv")
    rock["specimen"]["genesis"].update(width=0.03, height=0.06)  # ~3,700 grains: seconds of genesis
    sc = creepdem.scenario_from_dict(rock)
    print("started", flush=True)
    try:
        creepdem.obtain_specimen(sc)
        print("not interrupted", flush=True)
    except KeyboardInterrupt:
        print(f"interrupted {(out / 'big.csv').exists()}", flush=True)
""")


def test_sigint_stops_a_genesis_with_keyboard_interrupt_and_saves_no_specimen(tmp_path):
    # Without the genesis looking for it, Python sees Ctrl-C only after obtain_specimen returns:
    # the specimen is made and saved first ("not interrupted", or "interrupted True").
    script = tmp_path / "long_genesis.py"
    script.write_text(GENESIS_SCRIPT)
    here = str(pathlib.Path(__file__).resolve().parent)
    child = subprocess.Popen([sys.executable, str(script), package_dir(), here, str(tmp_path)], stdout=subprocess.PIPE,
                             text=True)
    assert child.stdout.readline().strip() == "started"
    time.sleep(0.5)
    child.send_signal(signal.SIGINT)
    out, _ = child.communicate(timeout=120)
    assert child.returncode == 0
    assert out.split() == ["interrupted", "False"], out
