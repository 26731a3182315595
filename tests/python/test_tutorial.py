"""docs/python.md's tutorial runs as written: its code blocks, in order, in a fresh working folder (the
examples folder linked into it), so the documentation cannot drift from the API. What the tutorial
prints is checked against the world it leaves behind."""

import os
import pathlib
import re

import pytest

from conftest import SOURCE_DIR


def tutorial_blocks():
    text = (SOURCE_DIR / "docs" / "python.md").read_text()
    tutorial = text[text.index("## Tutorial"):text.index("## Examples")]
    return re.findall(r"```python\n(.*?)```", tutorial, flags=re.S)


def test_the_tutorial_runs_as_written(tmp_path, monkeypatch):
    blocks = tutorial_blocks()
    assert len(blocks) >= 2  # the test, and the cyclic load that continues it
    os.symlink(SOURCE_DIR / "examples", tmp_path / "examples")
    monkeypatch.chdir(tmp_path)
    monkeypatch.setenv("MPLBACKEND", "Agg")
    namespace = {"__name__": "tutorial"}
    for k, block in enumerate(blocks):
        exec(compile(block, f"docs/python.md (tutorial block {k + 1})", "exec"), namespace)
    out = pathlib.Path("out/my_test")
    for name in ("history.csv", "cracks.csv", "summary.json", "curve.png"):
        assert (out / name).is_file(), name
    test, ramp = namespace["test"], namespace["ramp"]
    assert ramp.peak_stress > 0.0
    h = test.history
    # Three more load-unload cycles after the tutorial's first: each ends unloaded below its peak.
    assert h["axial_stress"][-1] <= ramp.peak_stress
    assert len(h["axial_strain"]) > ramp.last_row
