"""Reads the ParaView files `sphysics` wrote for a run back with meshio (a VTK reader from
PyPI, independent of this project) and checks them against the run's own files.

usage: python3 vtu_check.py RUN_DIR

For every particle file of RUN_DIR (IPART, PART_nnnn, EPART) there must be vtu/NAME.vtu with
np points (x, 0, z) and np vertex cells, whose fields equal the particle file's columns
(velocity = (u, 0, w), pressure, density, mass: the REAL(4) values; positions: the values of the
text), `kind` the class of each particle from INDAT's nb, nbf and Floating_Bodies.txt, and
`vorticity` the VORT_nnnn values where the run wrote them. vtu/PART.pvd must list every file
once with its simulation time: 0 for IPART, the n-th data line of DT for PART_n, DT's last
line for EPART (runs without DETPART files). Prints one line and exits 0 when all hold.
"""

import os
import re
import sys
import xml.etree.ElementTree as ET

import meshio
import numpy as np


def fail(msg):
    print("vtu check FAILED: " + msg)
    sys.exit(1)


def records(path, np_):
    """The np records of a 7E16.8 particle file: positions as float64, the rest as float32."""
    with open(path) as f:
        lines = f.read().splitlines()
    if len(lines) < np_:
        fail(f"{path}: {len(lines)} records, expected {np_}")
    cols = [[float(l[16 * k:16 * k + 16]) for l in lines[:np_]] for k in range(7)]
    pos = [np.array(c, dtype=np.float64) for c in cols[:2]]
    rest = [np.array(c, dtype=np.float64).astype(np.float32) for c in cols[2:]]
    return pos + rest


def expected_kinds(run, np_, nb, nbf):
    kinds = np.zeros(np_, dtype=np.uint8)
    kinds[:nbf] = 1
    kinds[nbf:nb] = 2
    fb = os.path.join(run, "Floating_Bodies.txt")
    if os.path.isfile(fb):
        tok = open(fb).read().split()
        if tok and int(tok[0]) == 1:
            start = int(tok[1])
            # ten lines per body; its last value is nb_FB, the body's last particle
            groups = open(fb).read().splitlines()[2:]
            for g in range(0, len(groups) - 9, 10):
                end = int(groups[g + 9].split()[0])
                kinds[start:end] = 3
                start = end
    return kinds


def vtk_same(path, m):
    """Where the `vtk` wheel is installed too, ParaView's own reader must see the same data."""
    try:
        import vtk
        from vtk.util.numpy_support import vtk_to_numpy
    except ImportError:
        return
    r = vtk.vtkXMLUnstructuredGridReader()
    r.SetFileName(path)
    r.Update()
    g = r.GetOutput()
    if g.GetNumberOfPoints() != len(m.points) or g.GetNumberOfCells() != len(m.points):
        fail(f"{path}: VTK reads {g.GetNumberOfPoints()} points, {g.GetNumberOfCells()} cells")
    if not np.array_equal(vtk_to_numpy(g.GetPoints().GetData()), m.points, equal_nan=True):
        fail(f"{path}: VTK reads other points")
    pd = g.GetPointData()
    names = sorted(pd.GetArrayName(k) for k in range(pd.GetNumberOfArrays()))
    if names != sorted(m.point_data):
        fail(f"{path}: VTK reads the fields {names}, meshio {sorted(m.point_data)}")
    for n in names:
        if not np.array_equal(vtk_to_numpy(pd.GetArray(n)).reshape(m.point_data[n].shape), m.point_data[n],
                              equal_nan=True):
            fail(f"{path}: VTK reads another {n}")


def main():
    run = sys.argv[1]
    indat = open(os.path.join(run, "INDAT")).read().splitlines()
    np_, nb, nbf = (int(indat[k].split()[0]) for k in (25, 26, 27))
    i_vort = int(indat[43].split()[0])
    names = sorted(os.listdir(run))
    if any(n.startswith("DETPART_") for n in names):
        fail("this check maps DT lines to PART files, which DETPART files interleave")
    parts = [n for n in names if re.fullmatch(r"PART_\d{4,}", n)]
    frames = (["IPART"] if "IPART" in names else []) + parts + (["EPART"] if "EPART" in names else [])

    dt = []
    for l in open(os.path.join(run, "DT")).read().splitlines():
        v = l.split()
        if len(v) == 4:
            try:
                dt.append(np.float32(float(v[0])))
            except ValueError:  # the header line
                pass
    want_time = {"IPART": np.float32(0.0)}
    for n in parts:
        want_time[n] = dt[int(n[5:]) - 1]
    if "EPART" in frames:
        want_time["EPART"] = dt[-1]

    root = ET.parse(os.path.join(run, "vtu", "PART.pvd")).getroot()
    sets = root.findall("./Collection/DataSet")
    got = {d.get("file"): np.float32(float(d.get("timestep"))) for d in sets}
    if len(got) != len(sets):
        fail("PART.pvd lists a file twice")
    if sorted(got) != sorted(f + ".vtu" for f in frames):
        fail(f"PART.pvd lists {sorted(got)}, expected one entry per file of {frames}")
    times = [float(d.get("timestep")) for d in sets]
    if times != sorted(times):
        fail("PART.pvd is not in time order")
    for f in frames:
        if got[f + ".vtu"] != want_time[f]:
            fail(f"PART.pvd: {f} at {got[f + '.vtu']!r}, the run's output time is {want_time[f]!r}")

    kinds = expected_kinds(run, np_, nb, nbf)
    for f in frames:
        m = meshio.read(os.path.join(run, "vtu", f + ".vtu"))
        x, z, u, w, rho, p, mass = records(os.path.join(run, f), np_)
        if m.points.shape != (np_, 3):
            fail(f"{f}.vtu: points {m.points.shape}, expected ({np_}, 3)")
        if len(m.cells) != 1 or m.cells[0].type != "vertex" or len(m.cells[0].data) != np_:
            fail(f"{f}.vtu: cells {m.cells}, expected {np_} vertex cells")
        if not np.array_equal(m.cells[0].data.ravel(), np.arange(np_)):
            fail(f"{f}.vtu: vertex cells do not hold the points in order")
        pd = m.point_data

        def same(what, a, b):
            # a NaN (written by a run that went unstable) must be a NaN in the .vtu
            if a.shape != b.shape or a.dtype != b.dtype or not np.array_equal(a, b, equal_nan=True):
                bad = np.flatnonzero(a != b)[:3] if a.shape == b.shape else "shape"
                fail(f"{f}.vtu: {what} differs from {f} (first particles {bad})")

        same("x", m.points[:, 0], x)
        same("y", m.points[:, 1], np.zeros(np_))
        same("z", m.points[:, 2], z)
        vel = pd["velocity"]
        same("velocity u", vel[:, 0], u)
        same("velocity (y)", vel[:, 1], np.zeros(np_, dtype=np.float32))
        same("velocity w", vel[:, 2], w)
        same("pressure", pd["pressure"], p)
        same("density", pd["density"], rho)
        same("mass", pd["mass"], mass)
        same("kind", pd["kind"], kinds)
        vort = None
        if i_vort == 1:
            vf = "fort.34" if f == "EPART" else ("VORT_" + f[5:] if f.startswith("PART_") else None)
            if vf and os.path.isfile(os.path.join(run, vf)):
                vort = np.array([float(l) for l in open(os.path.join(run, vf)).read().split()][:np_],
                                dtype=np.float64).astype(np.float32)
        if vort is None:
            if "vorticity" in pd:
                fail(f"{f}.vtu: has vorticity but the run wrote none for {f}")
        else:
            if "vorticity" not in pd:
                fail(f"{f}.vtu: no vorticity field, the run wrote it")
            same("vorticity", pd["vorticity"], vort)
        vtk_same(os.path.join(run, "vtu", f + ".vtu"), m)
    nv = sum(1 for f in frames if f.startswith("PART_"))
    try:
        import vtk
        also = f" and VTK {vtk.vtkVersion.GetVTKVersion()}"
    except ImportError:
        also = ""
    print(f"vtu check: {len(frames)} files ({nv} PART) read back with meshio {meshio.__version__}{also}: "
          f"{np_} points each, fields and times equal to the run's")


if __name__ == "__main__":
    main()
