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


def test_vtk_files_open_in_vtk_with_the_documented_arrays(tmp_path, specimen_dir):
    d = tiny_rock(specimen_dir / "tiny.csv")
    d["protocol"]["stop_fraction"] = 0.9
    d["protocol"]["strain_rate"] = 2.0
    d["output"] = {"history_every": 100, "vtk": True, "snapshot_every": 5000}
    sc = creepdem.scenario_from_dict(d)
    run = tmp_path / "run"
    assert creepdem.run_scenario(sc, out_dir=run, pictures=False) == 0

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
