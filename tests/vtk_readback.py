#!/usr/bin/env python3
"""vtk_readback.py: read the frames io_vtk_frames wrote with VTK itself.

    vtk_readback.py DIR

DIR holds frames.pvd, the frame_*.vtu it lists and a text sidecar
frame_*.vtu.txt per frame (written by the C side from its own reader):
a line "points N cells M", then for every array a line "NAME NCOMP NVALUES"
followed by a line of values (%.17g). Checks: the collection lists every
frame with its timestep; each frame opens in vtkXMLUnstructuredGridReader
without errors; point and cell counts; every array's name, component count
and values (binary frames exactly, the ASCII one to 1e-15 relative); all
cells are triangles; the director is the active vector array and a
vtkGlyph3D oriented by it gives one glyph per point. Exit status 0 on
success, 1 with a message on the first failure.
"""
import math
import os
import sys
import xml.etree.ElementTree as ET

import vtk


def fail(msg):
    print("vtk_readback: " + msg, file=sys.stderr)
    sys.exit(1)


def read_sidecar(path):
    with open(path) as f:
        head = f.readline().split()
        if len(head) != 4 or head[0] != "points" or head[2] != "cells":
            fail("%s: bad first line" % path)
        arrays = {}
        while True:
            line = f.readline()
            if not line:
                break
            name, ncomp, n = line.split()
            values = [float(v) for v in f.readline().split()]
            if len(values) != int(n):
                fail("%s: array %s has %d values, header says %s" % (path, name, len(values), n))
            arrays[name] = (int(ncomp), values)
    return int(head[1]), int(head[3]), arrays


def values_of(arr):
    n = arr.GetNumberOfTuples() * arr.GetNumberOfComponents()
    return [arr.GetValue(i) for i in range(n)]


def same(a, b, rel):
    if rel == 0:
        return a == b
    return abs(a - b) <= rel * max(abs(a), abs(b), 1e-300) or a == b


def check_frame(path, sidecar):
    nv, nf, want = read_sidecar(sidecar)
    errors = []
    observer = vtk.vtkFileOutputWindow()  # keep VTK from opening a window
    observer.SetFileName(os.devnull)
    vtk.vtkOutputWindow.SetInstance(observer)
    reader = vtk.vtkXMLUnstructuredGridReader()
    reader.SetFileName(path)
    reader.AddObserver("ErrorEvent", lambda o, e: errors.append(e))
    reader.Update()
    if errors or reader.GetErrorCode() != 0:
        fail("%s: VTK reported an error reading it" % path)
    grid = reader.GetOutput()
    if grid.GetNumberOfPoints() != nv or grid.GetNumberOfCells() != nf:
        fail("%s: %d points, %d cells; the sidecar says %d, %d"
             % (path, grid.GetNumberOfPoints(), grid.GetNumberOfCells(), nv, nf))
    with open(path, "rb") as f:
        ascii = b'format="ascii"' in f.read(4096)
    rel = 1e-15 if ascii else 0
    # points
    pts = grid.GetPoints().GetData()
    if pts.GetNumberOfComponents() != 3:
        fail("%s: points do not have 3 components" % path)
    got = values_of(pts)
    for i, (a, b) in enumerate(zip(got, want["Points"][1])):
        if not same(a, b, rel):
            fail("%s: point coordinate %d is %r, sidecar %r" % (path, i, a, b))
    # triangles
    conn = want["connectivity"][1]
    for c in range(nf):
        if grid.GetCellType(c) != vtk.VTK_TRIANGLE:
            fail("%s: cell %d is not a triangle" % (path, c))
        ids = grid.GetCell(c).GetPointIds()
        if ids.GetNumberOfIds() != 3 or [ids.GetId(k) for k in range(3)] != [int(v) for v in conn[3 * c:3 * c + 3]]:
            fail("%s: cell %d has the wrong vertices" % (path, c))
    # arrays
    expect = {"activity": 1, "activity_zone": 1, "zone": 1, "pinned": 1, "kappa": 1, "cperp": 1, "H": 1, "K": 1,
              "c1": 1, "c2": 1, "director": 3, "normal": 3}
    pd, cd = grid.GetPointData(), grid.GetCellData()
    names = [pd.GetArrayName(i) for i in range(pd.GetNumberOfArrays())]
    if sorted(names) != sorted(expect):
        fail("%s: point arrays %s, expected %s" % (path, names, sorted(expect)))
    if [cd.GetArrayName(i) for i in range(cd.GetNumberOfArrays())] != ["charge"]:
        fail("%s: cell arrays are not just 'charge'" % path)
    for kind, data, count, names_nc in (("point", pd, nv, expect), ("cell", cd, nf, {"charge": 1})):
        for name, nc in names_nc.items():
            arr = data.GetArray(name)
            key = "%s:%s" % (kind, name)
            if arr is None or key not in want:
                fail("%s: array %s missing" % (path, key))
            if arr.GetNumberOfComponents() != nc or want[key][0] != nc:
                fail("%s: array %s has %d components, expected %d" % (path, key, arr.GetNumberOfComponents(), nc))
            if arr.GetNumberOfTuples() != count:
                fail("%s: array %s has %d tuples, expected %d" % (path, key, arr.GetNumberOfTuples(), count))
            got = values_of(arr)
            for i, (a, b) in enumerate(zip(got, want[key][1])):
                if not same(a, b, rel):
                    fail("%s: %s[%d] is %r, sidecar %r" % (path, key, i, a, b))
    charges = values_of(cd.GetArray("charge"))
    if any(q not in (0.0, 0.5, -0.5) for q in charges):
        fail("%s: a face charge is not 0 or +-1/2" % path)
    # attributes and a glyph filter oriented by the director
    if pd.GetVectors() is None or pd.GetVectors().GetName() != "director":
        fail("%s: 'director' is not the active vector array" % path)
    if pd.GetNormals() is None or pd.GetNormals().GetName() != "normal":
        fail("%s: 'normal' is not the active normal array" % path)
    arrow = vtk.vtkArrowSource()
    arrow.Update()
    glyph = vtk.vtkGlyph3D()
    glyph.SetInputData(grid)
    glyph.SetSourceConnection(arrow.GetOutputPort())
    glyph.SetVectorModeToUseVector()
    glyph.SetInputArrayToProcess(1, 0, 0, vtk.vtkDataObject.FIELD_ASSOCIATION_POINTS, "director")
    glyph.OrientOn()
    glyph.SetScaleModeToDataScalingOff()
    glyph.Update()
    per = arrow.GetOutput().GetNumberOfPoints()
    if glyph.GetOutput().GetNumberOfPoints() != nv * per:
        fail("%s: the glyph filter made %d points, expected %d" % (path, glyph.GetOutput().GetNumberOfPoints(), nv * per))
    unit = 0
    d = pd.GetArray("director")
    for i in range(nv):
        x, y, z = d.GetTuple3(i)
        unit += abs(math.sqrt(x * x + y * y + z * z) - 1) < 1e-9
    if unit != nv:
        fail("%s: %d of %d directors are not unit vectors" % (path, nv - unit, nv))
    return ascii


def main():
    if len(sys.argv) != 2:
        fail("usage: vtk_readback.py DIR")
    d = sys.argv[1]
    pvd = os.path.join(d, "frames.pvd")
    if not os.path.exists(pvd):
        fail("%s does not exist (run io_vtk_frames first)" % pvd)
    root = ET.parse(pvd).getroot()
    if root.tag != "VTKFile" or root.get("type") != "Collection":
        fail("%s is not a VTK collection" % pvd)
    sets = root.findall("./Collection/DataSet")
    frames = sorted(f for f in os.listdir(d) if f.startswith("frame_") and f.endswith(".vtu"))
    listed = [s.get("file") for s in sets]
    if sorted(listed) != frames or not frames:
        fail("the collection lists %s, the directory holds %s" % (listed, frames))
    times = [float(s.get("timestep")) for s in sets]
    if times != sorted(times) or len(set(times)) != len(times):
        fail("timesteps %s are not increasing" % times)
    kinds = []
    for s, t in zip(sets, times):
        name = s.get("file")
        if int(name[len("frame_"):-len(".vtu")]) != int(t):
            fail("%s is listed at timestep %g" % (name, t))
        path = os.path.join(d, name)
        kinds.append(check_frame(path, path + ".txt"))
    print("vtk_readback: %d frames (%d binary, %d ascii) read by VTK %s, every array as written"
          % (len(sets), kinds.count(False), kinds.count(True), vtk.vtkVersion.GetVTKVersion()))


if __name__ == "__main__":
    main()
