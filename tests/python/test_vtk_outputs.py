"""The ParaView outputs read by VTK itself (Debian python3-vtk9), as a ParaView user would: every series
opens, the arrays of docs/output-files.md are there with one tuple per particle, contact or crack,
the first contacts frame holds the bonded network, and the crack dataset reproduces cracks.csv."""

import csv
import xml.etree.ElementTree as ET

import pytest

import creepdem
from conftest import tiny_rock

vtk = pytest.importorskip("vtkmodules.vtkIOXML")
numpy_support = pytest.importorskip("vtkmodules.util.numpy_support")


def read(path):
    reader = vtk.vtkXMLPolyDataReader()
    reader.SetFileName(str(path))
    reader.Update()
    return reader.GetOutput()


def arrays(data, kind):
    fields = data.GetPointData() if kind == "point" else data.GetCellData()
    return {fields.GetArrayName(k): numpy_support.vtk_to_numpy(fields.GetArray(k)) for k in range(fields.GetNumberOfArrays())}


def series(run, name):
    root = ET.parse(run / name).getroot()
    return [run / d.get("file") for d in root.iter("DataSet")]


@pytest.fixture(scope="module")
def vtk_run(tmp_path_factory, specimen_dir):
    """One uniaxial run past its peak with a snapshot every 5,000 steps, shared by the tests below."""
    d = tiny_rock(specimen_dir / "tiny.csv")
    d["protocol"]["stop_fraction"] = 0.9
    d["protocol"]["strain_rate"] = 2.0
    d["output"] = {"history_every": 100, "vtk": True, "snapshot_every": 5000}
    run = tmp_path_factory.mktemp("vtk") / "run"
    assert creepdem.run_scenario(creepdem.scenario_from_dict(d), out_dir=run, pictures=False) == 0
    return run


def test_vtk_files_open_in_vtk_with_the_documented_arrays(vtk_run):
    run = vtk_run

    particles = series(run, "particles.pvd")
    contacts = series(run, "contacts.pvd")
    cracks = series(run, "cracks.pvd")
    assert len(particles) == len(contacts) == len(cracks) >= 3

    first = read(particles[0])
    n = first.GetNumberOfPoints()
    assert n > 300
    p = arrays(first, "point")
    for name, components in [("radius", 1), ("displacement", 3), ("velocity", 3), ("angular_velocity", 1),
                             ("group", 1), ("id", 1)]:
        assert name in p, name
        assert p[name].shape[0] == n
        assert (p[name].ndim == 1 and components == 1) or p[name].shape[1] == components
    assert abs(p["displacement"]).max() == 0.0  # measured from the first snapshot
    last = arrays(read(particles[-1]), "point")
    assert abs(last["displacement"]).max() > 0.0

    # The first contacts frame is written after the contact search: the bonded network is there.
    net = read(contacts[0])
    c = arrays(net, "cell")
    assert net.GetNumberOfCells() > n  # ~2 contacts per grain in a bonded packing
    for name in ["normal_force", "shear_force", "normal", "model", "with_wall"]:
        assert name in c, name
    assert abs((c["normal"][:, :2] ** 2).sum(axis=1) - 1.0).max() < 1e-12  # unit normals
    assert set(c["model"]) <= {0, 1, 2, 3}  # the ids of docs/output-files.md

    # The last crack frame is cracks.csv: the same positions and types, in order.
    rows = list(csv.DictReader(open(run / "cracks.csv")))
    assert len(rows) > 0
    cr = read(cracks[-1])
    assert cr.GetNumberOfPoints() == len(rows)
    k = arrays(cr, "point")
    points = numpy_support.vtk_to_numpy(cr.GetPoints().GetData())
    for i, row in enumerate(rows):
        assert points[i, 0] == float(row["x"]) and points[i, 1] == float(row["y"])
        assert k["type"][i] == (1 if row["type"] == "tension" else 2)
        assert k["time"][i] == float(row["time"])
        assert k["normal_stress"][i] == float(row["normal_stress"])
    assert read(cracks[0]).GetNumberOfPoints() == 0


def test_contact_arrays_name_their_model_carry_the_bond_and_sum_to_the_grain_forces(vtk_run):
    """The contacts' model ids resolve through the file's own lookup table (FieldData "model_names"), the
    force vector is fn n + fs t (t = n turned +90°), bonds are intact (1, failure ratio in [0, 1)) or
    broken (2), and each grain's contact_force is the sum of the forces of its contacts in the contacts
    file (body 2 gets +F, body 1 -F), matched by their exact end points: an independent summation."""
    run = vtk_run
    frames = list(zip(series(run, "particles.pvd"), series(run, "contacts.pvd")))
    numpy = pytest.importorskip("numpy")
    saw_broken = False
    for particles_file, contacts_file in frames[1:]:  # frame 0: the network before any force
        net = read(contacts_file)
        names = net.GetFieldData().GetAbstractArray("model_names")
        assert [names.GetValue(k) for k in range(names.GetNumberOfValues())] == \
            ["linear", "parallel_bond", "burgers", "smooth_joint"]
        c = arrays(net, "cell")
        n, fn, fs = c["normal"], c["normal_force"], c["shear_force"]
        expected = numpy.stack([fn * n[:, 0] - fs * n[:, 1], fn * n[:, 1] + fs * n[:, 0]], axis=1)
        assert numpy.abs(c["force"][:, :2] - expected).max() <= 1e-12 * max(1.0, numpy.abs(expected).max())
        bonded = c["model"] == 1
        assert set(c["bond_state"][bonded]) <= {1, 2} and set(c["bond_state"][~bonded]) == {0}
        intact = c["bond_state"] == 1
        assert intact.any()
        assert (c["failure_ratio"][intact] >= 0).all() and (c["failure_ratio"][intact] < 1).all()
        assert (c["failure_ratio"][~intact] == 0).all() and (c["bond_moment"][~intact] == 0).all()
        saw_broken |= bool((c["bond_state"] == 2).any())

        grains = read(particles_file)
        xy = numpy_support.vtk_to_numpy(grains.GetPoints().GetData())[:, :2]
        index = {(x, y): i for i, (x, y) in enumerate(map(tuple, xy))}
        ends = numpy_support.vtk_to_numpy(net.GetPoints().GetData())[:, :2]
        total = numpy.zeros((len(xy), 2))
        for k in range(net.GetNumberOfCells()):
            f = c["force"][k, :2]
            total[index[tuple(ends[2 * k + 1])]] += f  # body 2: the grain of a grain-wall contact
            if not c["with_wall"][k]:
                total[index[tuple(ends[2 * k])]] -= f
        got = arrays(grains, "point")["contact_force"][:, :2]
        assert numpy.abs(got - total).max() <= 1e-9 * numpy.abs(c["force"]).max()
    assert saw_broken  # the test runs past the peak: broken bonds still in contact are shown as such


def test_the_vtk_pictures_example_redraws_the_run_from_its_vtk_files(vtk_run):
    """examples/python/vtk_pictures.py needs only VTK and matplotlib: it draws both pictures and counts the
    cracks of the last frame, which are the run's (summary.json, counted by creepdem)."""
    import json
    import pathlib
    import subprocess
    import sys

    pytest.importorskip("matplotlib")
    script = pathlib.Path(__file__).parents[2] / "examples" / "python" / "vtk_pictures.py"
    r = subprocess.run([sys.executable, str(script), str(vtk_run)], capture_output=True, text=True, check=False)
    assert r.returncode == 0, r.stderr
    counts = json.loads((vtk_run / "summary.json").read_text())["cracks"]
    assert f"cracks: {counts['tension']} tension / {counts['shear']} shear" in r.stdout, r.stdout
    for name in ["cracks.png", "forces.png"]:
        assert (vtk_run / "vtk_pictures" / name).stat().st_size > 10_000, name
