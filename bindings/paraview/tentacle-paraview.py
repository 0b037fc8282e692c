"""tentacle-paraview.py: a tentacle run in ParaView.

    pvpython tentacle-paraview.py RUN_DIR [--png FILE] [--state FILE]
        [--time SWEEP] [--size PIXELS]

Opens RUN_DIR/run.pvd: block 0, the surface, coloured by activity
(yellow active, blue inactive) with its directors as short line glyphs;
block 1, the defect points (frames/defects_*.vtp), as spheres coloured
by charge (+1 red, +1/2 magenta, -1/2 cyan, -1 black), the tubes' tips
and bases included. Saves a ParaView state (default RUN_DIR/run.pvsm:
`paraview --state=RUN_DIR/run.pvsm` opens the same scene, with time
controls) and, with --png, a picture at the last sweep (or --time).
Offscreen: `pvpython --force-offscreen-rendering` (Debian's ParaView
needs an X display even so: `xvfb-run -a pvpython ...`).
"""
import argparse
import os
import sys

from paraview.simple import (  # noqa: E402 (pvpython's module)
    ExtractBlock, Glyph, GetActiveViewOrCreate, GetAnimationScene, GetColorTransferFunction,
    PVDReader, Render, ResetCamera, SaveScreenshot, SaveState, Show)


def main():
    ap = argparse.ArgumentParser(description="a tentacle run in ParaView")
    ap.add_argument("run_dir")
    ap.add_argument("--png", help="write a picture here")
    ap.add_argument("--state", help="ParaView state file (default RUN_DIR/run.pvsm)")
    ap.add_argument("--time", type=float, help="the sweep to show (default: the last)")
    ap.add_argument("--size", type=int, default=800, help="picture size in pixels")
    a = ap.parse_args()
    pvd = os.path.join(a.run_dir, "run.pvd")
    if not os.path.isfile(pvd):
        sys.exit("tentacle-paraview.py: %s: no run.pvd (a run with frame_every > 0)" % a.run_dir)
    reader = PVDReader(FileName=pvd)
    times = list(reader.TimestepValues or [0.0])
    t = a.time if a.time is not None else times[-1]
    scene = GetAnimationScene()
    scene.UpdateAnimationUsingDataTimeSteps()
    scene.AnimationTime = t
    view = GetActiveViewOrCreate("RenderView")
    view.ViewSize = [a.size, a.size]
    if hasattr(view, "UseColorPaletteForBackground"):
        view.UseColorPaletteForBackground = 0
    view.Background = [1, 1, 1]
    view.OrientationAxesVisibility = 0

    surface = ExtractBlock(Input=reader, Selectors=["/Root/Block0"])
    s = Show(surface, view)
    s.SetRepresentationType("Surface")
    s.ColorArrayName = ["POINTS", "activity"]
    lut = GetColorTransferFunction("activity")
    lut.RGBPoints = [0.0, 0.16, 0.36, 0.82, 1.0, 0.98, 0.82, 0.10]
    lut.Discretize = 1
    lut.NumberOfTableValues = 2
    s.LookupTable = lut

    names = surface.PointData.keys()
    if "director" in names:
        dirs = Glyph(Input=surface, GlyphType="Line")
        dirs.OrientationArray = ["POINTS", "director"]
        dirs.ScaleArray = ["POINTS", "No scale array"]
        dirs.ScaleFactor = 0.8
        dirs.GlyphMode = "Every Nth Point"
        dirs.Stride = 2
        g = Show(dirs, view)
        g.ColorArrayName = [None, ""]
        g.AmbientColor = g.DiffuseColor = [0.05, 0.05, 0.05]
        g.LineWidth = 1.5

    if len(times) and reader.GetDataInformation().GetNumberOfPoints() > 0:
        points = ExtractBlock(Input=reader, Selectors=["/Root/Block1"])
        points.UpdatePipeline(t)
        if points.GetDataInformation().GetNumberOfPoints() > 0:
            spheres = Glyph(Input=points, GlyphType="Sphere")
            spheres.ScaleArray = ["POINTS", "No scale array"]
            spheres.ScaleFactor = 1.6
            spheres.GlyphMode = "All Points"
            d = Show(spheres, view)
            d.ColorArrayName = ["POINTS", "charge"]
            qlut = GetColorTransferFunction("charge")
            qlut.InterpretValuesAsCategories = 1
            qlut.Annotations = ["1", "+1", "0.5", "+1/2", "-0.5", "-1/2", "-1", "-1"]
            qlut.IndexedColors = [0.86, 0.08, 0.08, 0.85, 0.10, 0.85, 0.05, 0.85, 0.90, 0, 0, 0]
            d.LookupTable = qlut

    view.CameraPosition = [0, -1, 0]
    view.CameraFocalPoint = [0, 0, 0]
    view.CameraViewUp = [0, 0, 1]
    ResetCamera(view)
    Render(view)
    state = a.state or os.path.join(a.run_dir, "run.pvsm")
    SaveState(state)
    if a.png:
        SaveScreenshot(a.png, view, ImageResolution=[a.size, a.size])
    print("%s%s" % (state, (", " + a.png) if a.png else ""))


if __name__ == "__main__":
    main()
