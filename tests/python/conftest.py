"""pytest set-up: the package from the build tree (CREEPDEM_PYTHON_PATH, set by ctest), and helpers."""

import os
import pathlib
import sys

_build = os.environ.get("CREEPDEM_PYTHON_PATH")
if _build is None:  # run by hand: the release build of this checkout
    _build = str(pathlib.Path(__file__).resolve().parents[2] / "build" / "release" / "python")
sys.path.insert(0, _build)

import pytest  # noqa: E402

SOURCE_DIR = pathlib.Path(__file__).resolve().parents[2]


def table7_contacts(cohesion=30e6):
    """The contact tables of the paper's Table 7 (linear part and bond at 1.45 GPa, kn/ks = 1.5)."""
    linear = {"model": "linear", "effective_modulus": 1.45e9, "stiffness_ratio": 1.5, "friction": 0.5}
    return {
        "bond_gap_tolerance": 1e-6,
        "ball_ball": dict(linear),
        "ball_wall": dict(linear, friction=0.0),
        "bond": {
            "model": "parallel_bond", "effective_modulus": 1.45e9, "stiffness_ratio": 1.5, "friction": 0.5,
            "bond_effective_modulus": 1.45e9, "bond_stiffness_ratio": 1.5, "tensile_strength": 30e6,
            "cohesion": cohesion, "friction_angle_deg": 30.0,
        },
    }


def tiny_rock(specimen_file, kind="uniaxial"):
    """A 10 mm x 20 mm bonded specimen (~400 grains), single-threaded, as a scenario dict."""
    return {
        "name": "tiny_rock",
        "simulation": {"timestep": "auto", "threads": 1},
        "specimen": {
            "file": str(specimen_file),
            "genesis": {"width": 0.01, "height": 0.02, "radius_min": 0.2e-3, "radius_max": 0.5e-3, "porosity": 0.16,
                        "density": 2600.0, "effective_modulus": 1.45e9, "stiffness_ratio": 1.5, "friction": 0.5,
                        "seed": 5},
        },
        "contacts": table7_contacts(),
        "protocol": {"kind": kind, "strain_rate": 0.5, "stop_fraction": 0.7},
        "output": {"history_every": 100, "vtk": False},
    }


@pytest.fixture(scope="session")
def specimen_dir(tmp_path_factory):
    return tmp_path_factory.mktemp("specimens")
