#!/usr/bin/python3
"""porebox's VTK output read by VTK's own XML readers (Debian's python3-vtk9).

Runs a reduced coupled test with every VTK kind declared, then reads every file each
.pvd collection lists and checks it against the run: the number of bodies, contacts,
cells and walls, the arrays, the time and strain of each frame, the pore pressure of
the grid against series.csv at the same step, and the summary's frame count.
Usage: vtk_read.py POREBOX_BINARY SOURCE_DIR
"""
import csv
import shutil
import json
import math
import os
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET

try:
    from vtkmodules.vtkIOXML import (vtkXMLPolyDataReader, vtkXMLRectilinearGridReader,
                                     vtkXMLUnstructuredGridReader)
except ImportError as e:  # the set-up installs python3-vtk9
    sys.exit(f"vtk_read.py: VTK's Python modules are missing ({e}): apt-get install python3-vtk9")

failures = []


def check(ok, what):
    if not ok:
        failures.append(what)


def read(path):
    reader = {".vtu": vtkXMLUnstructuredGridReader, ".vtp": vtkXMLPolyDataReader,
              ".vtr": vtkXMLRectilinearGridReader}[os.path.splitext(path)[1]]()
    reader.SetFileName(path)
    reader.Update()
    check(reader.GetErrorCode() == 0, f"{path}: VTK reader error {reader.GetErrorCode()}")
    return reader.GetOutput()


def field(data, name):
    return data.GetFieldData().GetArray(name).GetValue(0)


def main():
    binary, source = sys.argv[1], sys.argv[2]
    out = tempfile.mkdtemp(prefix="porebox_vtk_")
    scene = os.path.join(source, "scenes", "verify", "undrained_small.json")
    vtk = json.dumps({"interval_strain": 0.01, "every_steps": 0})
    subprocess.run([binary, "run", scene, "--out", out, "--force", "--quiet", "--set", f"vtk={vtk}",
                    "--set", "shear.axial_strain_end=0.02"], check=True, stdout=subprocess.DEVNULL)
    resolved = json.load(open(os.path.join(out, "scene.json")))
    summary = json.load(open(os.path.join(out, "summary.json")))
    rows = {int(float(r["step"])): r for r in csv.DictReader(open(os.path.join(out, "series.csv")))}
    bodies = resolved["grains"]["count"] + resolved["membrane"]["beads"]
    cells = resolved["fluid"]["cells_x"] * resolved["fluid"]["cells_y"]
    sigma3 = resolved["consolidation"]["sigma3"]
    vdir = os.path.join(out, "vtk")
    frames = {}
    for kind in ("bodies", "contacts", "pore_grid", "walls"):
        entries = ET.parse(os.path.join(vdir, kind + ".pvd")).getroot().find("Collection").findall("DataSet")
        frames[kind] = [(float(e.get("timestep")), os.path.join(vdir, e.get("file"))) for e in entries]
    n = len(frames["bodies"])
    check(n == 3, f"3 frames (0, 1, 2% strain), found {n}")
    check(summary.get("vtk_frames") == n, f"summary vtk_frames {summary.get('vtk_frames')} against {n} listed")
    for kind in frames:
        check(len(frames[kind]) == n, f"{kind}.pvd lists {len(frames[kind])} frames, bodies.pvd {n}")
    for k in range(n):
        t, path = frames["bodies"][k]
        b = read(path)
        check(b.GetNumberOfPoints() == bodies, f"{path}: {b.GetNumberOfPoints()} points, {bodies} bodies")
        check(b.GetNumberOfCells() == bodies, f"{path}: {b.GetNumberOfCells()} vertex cells")
        for name in ("id", "kind", "radius", "velocity", "angular_velocity", "displacement", "rotation",
                     "contact_force", "contacts", "local_shear_strain", "pore_pressure"):
            check(b.GetPointData().GetArray(name) is not None, f"{path}: no point array {name}")
        check(abs(field(b, "TimeValue") - t) <= 1e-12 * max(1.0, t), f"{path}: TimeValue against the .pvd's {t}")
        strain = field(b, "axial_strain")
        check(abs(strain - 0.01 * k) < 2e-4, f"{path}: axial strain {strain} for the frame at {0.01 * k}")
        kinds = b.GetPointData().GetArray("kind")
        beads = sum(1 for i in range(bodies) if kinds.GetValue(i) == 1)
        check(beads == resolved["membrane"]["beads"], f"{path}: {beads} beads")
        step = int(field(b, "step"))
        c = read(frames["contacts"][k][1])
        check(c.GetNumberOfCells() > 0 and c.GetNumberOfPoints() == 2 * c.GetNumberOfCells(),
              f"contacts frame {k}: {c.GetNumberOfCells()} lines, {c.GetNumberOfPoints()} points")
        fn = c.GetCellData().GetArray("normal_force")
        check(fn is not None and min(fn.GetValue(i) for i in range(c.GetNumberOfCells())) >= 0,
              f"contacts frame {k}: normal forces present and compressive")
        g = read(frames["pore_grid"][k][1])
        check(g.GetNumberOfCells() == cells, f"pore grid frame {k}: {g.GetNumberOfCells()} cells, {cells} expected")
        u = g.GetCellData().GetArray("pore_pressure")
        ratio = g.GetCellData().GetArray("pore_pressure_ratio")
        for i in range(cells):
            check(abs(ratio.GetValue(i) - u.GetValue(i) / sigma3) <= 1e-12 * (1 + abs(u.GetValue(i))),
                  f"pore grid frame {k} cell {i}: ratio is not u / sigma3")
        if step in rows:  # a series row at the same step: the same cell pressures
            nx = resolved["fluid"]["cells_x"]
            for i in range(cells):
                col = f"u_r{i // nx}_c{i % nx}_Pa"
                check(math.isclose(float(rows[step][col]), u.GetValue(i), rel_tol=1e-12, abs_tol=1e-9),
                      f"frame {k} step {step}: {col} {rows[step][col]} against the grid's {u.GetValue(i)}")
            check(int(float(rows[step]["contacts"])) == c.GetNumberOfCells(),
                  f"frame {k} step {step}: {rows[step]['contacts']} contacts in series.csv, {c.GetNumberOfCells()} lines")
        else:
            failures.append(f"frame {k}: no series row at its step {step}")
        w = read(frames["walls"][k][1])
        check(w.GetNumberOfCells() == 2, f"walls frame {k}: {w.GetNumberOfCells()} walls")
    if failures:
        print("\n".join(failures))
        sys.exit(1)
    shutil.rmtree(out)
    print(f"vtk_read.py: {n} frames of bodies, contacts, pore grid and walls read by VTK's XML readers")


main()
