#!/usr/bin/env python3
"""The run's crack and force-chain pictures redrawn from its ParaView files alone (VTK + matplotlib).

What a ParaView or python-vtk user can do with a creepdem run without creepdem: read the last frame of
particles.pvd, contacts.pvd, walls.pvd and cracks.pvd with VTK's own XML reader and draw
  RUN/vtk_pictures/cracks.png   grains, intact bonds (bond_state 1), cracks (tension red, shear blue)
  RUN/vtk_pictures/forces.png   contact normal forces as lines of width ~ |F| (compression navy,
                                tension orange), the pictures/*_forces.png of the run
Every array used is documented in docs/output-files.md. Needs Debian python3-vtk9 and python3-matplotlib.

Usage: python3 examples/python/vtk_pictures.py RUN_DIR [--frame K] [--dpi D]
  K: the frame's index in the series (default -1, the last); D: resolution (default 110)
"""
import argparse
import math
import pathlib
import sys
import xml.etree.ElementTree as ET

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.collections import LineCollection, PatchCollection  # noqa: E402
from matplotlib.patches import Circle  # noqa: E402
from vtkmodules.util.numpy_support import vtk_to_numpy  # noqa: E402
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader  # noqa: E402


def frame(run, series, k):
    """The k-th file of a .pvd series (its DataSet entries, in time order)."""
    files = [run / d.get("file") for d in ET.parse(run / series).getroot().iter("DataSet")]
    if not files:
        sys.exit(f"vtk_pictures.py: {run / series} lists no frames")
    return files[k]


def read(path):
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(str(path))
    reader.Update()
    data = reader.GetOutput()
    if data.GetNumberOfPoints() == 0 and not path.exists():
        sys.exit(f"vtk_pictures.py: cannot read {path}")
    return data


def points(data):
    return vtk_to_numpy(data.GetPoints().GetData())[:, :2] if data.GetNumberOfPoints() else []


def cell_array(data, name):
    return vtk_to_numpy(data.GetCellData().GetArray(name))


def point_array(data, name):
    return vtk_to_numpy(data.GetPointData().GetArray(name))


def segments(data):
    xy = points(data)
    return [(tuple(xy[2 * k]), tuple(xy[2 * k + 1])) for k in range(data.GetNumberOfCells())]


def axes(title, grains, dpi):
    xy = points(grains)
    r = point_array(grains, "radius")
    fig, ax = plt.subplots(figsize=(5.5, 8.0), dpi=dpi)
    ax.set_aspect("equal")
    pad = 2 * r.max()
    ax.set_xlim(xy[:, 0].min() - pad, xy[:, 0].max() + pad)
    ax.set_ylim(xy[:, 1].min() - pad, xy[:, 1].max() + pad)
    ax.set_axis_off()
    ax.set_title(title, fontsize=10)
    return fig, ax


def disks(ax, grains, face, edge):
    xy, r = points(grains), point_array(grains, "radius")
    ax.add_collection(PatchCollection([Circle(c, rad) for c, rad in zip(xy, r)], facecolor=face, edgecolor=edge,
                                      linewidth=0.2))


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("run", type=pathlib.Path)
    ap.add_argument("--frame", type=int, default=-1)
    ap.add_argument("--dpi", type=int, default=110)
    a = ap.parse_args()
    grains = read(frame(a.run, "particles.pvd", a.frame))
    contacts = read(frame(a.run, "contacts.pvd", a.frame))
    walls = read(frame(a.run, "walls.pvd", a.frame))
    cracks = read(frame(a.run, "cracks.pvd", a.frame))
    out = a.run / "vtk_pictures"
    out.mkdir(exist_ok=True)
    names = contacts.GetFieldData().GetAbstractArray("model_names")
    models = [names.GetValue(k) for k in range(names.GetNumberOfValues())]

    # Cracks: grains, intact bonds, one short line per crack across its bond (angle_deg, length).
    crack_type = point_array(cracks, "type") if cracks.GetNumberOfPoints() else []
    tension = int(sum(1 for t in crack_type if t == 1))
    shear = len(crack_type) - tension
    fig, ax = axes(f"{a.run.name}: {tension} tension (red) / {shear} shear (blue) cracks", grains, a.dpi)
    disks(ax, grains, "#e6e6e6", "#9a9a9a")
    bonds = [s for s, state in zip(segments(contacts), cell_array(contacts, "bond_state")) if state == 1]
    ax.add_collection(LineCollection(bonds, colors="#6b8e23", linewidths=0.3))
    if len(crack_type):
        xy, angle, length = points(cracks), point_array(cracks, "angle_deg"), point_array(cracks, "length")
        lines = [((x - 0.5 * l * math.cos(math.radians(t)), y - 0.5 * l * math.sin(math.radians(t))),
                  (x + 0.5 * l * math.cos(math.radians(t)), y + 0.5 * l * math.sin(math.radians(t))))
                 for (x, y), t, l in zip(xy, angle, length)]
        ax.add_collection(LineCollection(lines, colors=["#d62728" if t == 1 else "#1f4fbf" for t in crack_type],
                                         linewidths=1.2))
    ax.add_collection(LineCollection(segments(walls), colors="black", linewidths=2.0))
    fig.savefig(out / "cracks.png", bbox_inches="tight")
    plt.close(fig)

    # Force chains: every contact as a line as wide as its normal force.
    fn = cell_array(contacts, "normal_force")
    fmax = max(abs(fn).max(), 1e-300) if len(fn) else 1.0
    fig, ax = axes(f"{a.run.name}: contact normal forces (max {fmax:.3g} N)", grains, a.dpi)
    disks(ax, grains, "#f4f4f4", "#dddddd")
    order = sorted(range(len(fn)), key=lambda k: abs(fn[k]))  # the strongest on top
    segs = segments(contacts)
    ax.add_collection(LineCollection([segs[k] for k in order], linewidths=[0.1 + 2.5 * abs(fn[k]) / fmax for k in order],
                                     colors=["#1b2a6b" if fn[k] >= 0 else "#ff7f0e" for k in order]))
    ax.add_collection(LineCollection(segments(walls), colors="black", linewidths=2.0))
    fig.savefig(out / "forces.png", bbox_inches="tight")
    plt.close(fig)
    print(f"vtk_pictures.py: {grains.GetNumberOfPoints()} grains, {contacts.GetNumberOfCells()} contacts "
          f"({len(bonds)} intact bonds; models {', '.join(models)}), cracks: {tension} tension / {shear} shear -> {out}/cracks.png, forces.png")


if __name__ == "__main__":
    main()
