#!/usr/bin/env python3
"""vtk_rundir.py: read a run directory's frames with VTK itself.

    vtk_rundir.py RUNDIR [RUNDIR ...]

For each run directory: run.pvd is a VTK collection listing exactly the
frames/frame_*.vtu files present in part 0, each at the timestep of the
sweep in its name, in increasing order, and in part 1 exactly the
frames/defects_*.vtp present (runs with directors), each at its frame's
timestep, read by vtkXMLPolyDataReader with one vertex cell per point and
the point arrays charge, kind (0, 1 or 2) and tube. Every frame opens in
vtkXMLUnstructuredGridReader without errors, holds triangles only and
the point arrays activity, activity_zone, zone, pinned, kappa, cperp, H, K, c1, c2 (one
component), director, normal (three) and the cell array charge, with
one tuple per point (cell). A frame with a sidecar FRAME.vtu.txt (the
values the kernel held, dumped from Lua; format of vtk_readback.py) is
compared value by value (exactly for binary frames) and put through a
Glyph filter oriented by the director (vtk_readback.check_frame).
Exit status 0 on success, 1 with a message on the first failure.
"""
import os
import sys
import xml.etree.ElementTree as ET

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import vtk  # noqa: E402
import vtk_readback as vr  # noqa: E402

EXPECT = {"activity": 1, "activity_zone": 1, "zone": 1, "pinned": 1, "kappa": 1, "cperp": 1, "H": 1, "K": 1,
          "c1": 1, "c2": 1, "director": 3, "normal": 3}


def check_structure(path):
    errors = []
    reader = vtk.vtkXMLUnstructuredGridReader()
    reader.SetFileName(path)
    reader.AddObserver("ErrorEvent", lambda o, e: errors.append(e))
    reader.Update()
    if errors or reader.GetErrorCode() != 0:
        vr.fail("%s: VTK reported an error reading it" % path)
    g = reader.GetOutput()
    nv, nf = g.GetNumberOfPoints(), g.GetNumberOfCells()
    if nv < 4 or nf != 2 * nv - 4:
        vr.fail("%s: %d points and %d cells is not a closed triangulated sphere" % (path, nv, nf))
    for c in range(nf):
        if g.GetCellType(c) != vtk.VTK_TRIANGLE:
            vr.fail("%s: cell %d is not a triangle" % (path, c))
    pd, cd = g.GetPointData(), g.GetCellData()
    names = sorted(pd.GetArrayName(i) for i in range(pd.GetNumberOfArrays()))
    if names != sorted(EXPECT):
        vr.fail("%s: point arrays %s, expected %s" % (path, names, sorted(EXPECT)))
    for name, nc in EXPECT.items():
        a = pd.GetArray(name)
        if a.GetNumberOfComponents() != nc or a.GetNumberOfTuples() != nv:
            vr.fail("%s: %s has %d x %d values" % (path, name, a.GetNumberOfTuples(),
                                                    a.GetNumberOfComponents()))
    if cd.GetNumberOfArrays() != 1 or cd.GetArrayName(0) != "charge" or \
            cd.GetArray(0).GetNumberOfTuples() != nf:
        vr.fail("%s: the cell data is not one 'charge' value per triangle" % path)
    return nv, nf


def check_points(path):
    r = vtk.vtkXMLPolyDataReader()
    r.SetFileName(path)
    r.Update()
    if r.GetErrorCode() != 0:
        vr.fail("%s: VTK reports error %d" % (path, r.GetErrorCode()))
    pd = r.GetOutput()
    n = pd.GetNumberOfPoints()
    if pd.GetNumberOfVerts() != n:
        vr.fail("%s: %d vertex cells for %d points" % (path, pd.GetNumberOfVerts(), n))
    for name in ("charge", "kind", "tube"):
        a = pd.GetPointData().GetArray(name)
        if a is None or a.GetNumberOfTuples() != n:
            vr.fail("%s: no point array %s of %d values" % (path, name, n))
    kinds = pd.GetPointData().GetArray("kind")
    for i in range(n):
        if kinds.GetValue(i) not in (0, 1, 2):
            vr.fail("%s: point %d has kind %d" % (path, i, kinds.GetValue(i)))


def check_run(d):
    pvd = os.path.join(d, "run.pvd")
    if not os.path.exists(pvd):
        vr.fail("%s does not exist" % pvd)
    root = ET.parse(pvd).getroot()
    if root.tag != "VTKFile" or root.get("type") != "Collection":
        vr.fail("%s is not a VTK collection" % pvd)
    every = root.findall("./Collection/DataSet")
    sets = [s for s in every if s.get("part", "0") == "0"]
    points = [s for s in every if s.get("part") == "1"]
    if len(sets) + len(points) != len(every):
        vr.fail("%s: parts other than 0 and 1" % pvd)
    listed = [s.get("file") for s in sets]
    fdir = os.path.join(d, "frames")
    present = sorted("frames/" + f for f in os.listdir(fdir) if f.endswith(".vtu"))
    if sorted(listed) != present or not present:
        vr.fail("%s lists %s, the directory holds %s" % (pvd, listed, present))
    vtps = sorted("frames/" + f for f in os.listdir(fdir) if f.endswith(".vtp"))
    if sorted(s.get("file") for s in points) != vtps:
        vr.fail("%s lists %s in part 1, the directory holds %s"
                % (pvd, [s.get("file") for s in points], vtps))
    for s in points:
        name, t = s.get("file"), float(s.get("timestep"))
        if int(name[len("frames/defects_"):-len(".vtp")]) != int(t):
            vr.fail("%s is listed at timestep %g" % (name, t))
        check_points(os.path.join(d, name))
    times = [float(s.get("timestep")) for s in sets]
    if times != sorted(times) or len(set(times)) != len(times):
        vr.fail("%s: timesteps %s are not increasing" % (pvd, times))
    compared = 0
    for name, t in zip(listed, times):
        if int(name[len("frames/frame_"):-len(".vtu")]) != int(t):
            vr.fail("%s is listed at timestep %g" % (name, t))
        path = os.path.join(d, name)
        check_structure(path)
        if os.path.exists(path + ".txt"):
            vr.check_frame(path, path + ".txt")
            compared += 1
    print("vtk_rundir: %s: %d frames and %d defect files listed and read by VTK %s, "
          "%d compared value by value"
          % (d, len(sets), len(points), vtk.vtkVersion.GetVTKVersion(), compared))


def main():
    if len(sys.argv) < 2:
        vr.fail("usage: vtk_rundir.py RUNDIR [RUNDIR ...]")
    for d in sys.argv[1:]:
        check_run(d)


if __name__ == "__main__":
    main()
