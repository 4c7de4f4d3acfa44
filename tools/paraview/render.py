"""Render a fibermps result folder to PNG with ParaView (pvpython).

Particles are drawn as points coloured by one array, the fibers on top as lines coloured
by their orientation (a11 = cos^2 of the angle from x: 1 along x, 0 along y). The camera
is fitted to the domain, the colour range spans every time step (from the 0.5th to the
99.5th percentile of each, so a few stray particles do not wash out the rest; --range sets
it), and the legends carry the units the frames state (field data "<array>_unit").

    xvfb-run -a pvpython tools/paraview/render.py out/t_bifurcation [--array pressure]
        [--time last|first|T] [--sequence] [--out DIR] [--size WxH] [--range LO HI]

--sequence writes one numbered PNG per time step (for an animation); otherwise one image
at --time (default: the last step). Images go to DIR (default: RESULT/images).
"""
import argparse
import os
import sys

import numpy
from paraview import simple as pv
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader


def first_file(series_dir):
    files = sorted(f for f in os.listdir(series_dir) if f.endswith(".vtp"))
    if not files:
        sys.exit("render.py: no .vtp files in %s" % series_dir)
    return os.path.join(series_dir, files[0])


def read(vtp):
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(vtp)
    reader.Update()
    return reader.GetOutput()


def units_of(vtp):
    """{array name: unit} from a frame's field data."""
    field = read(vtp).GetFieldData()
    units = {}
    for k in range(field.GetNumberOfArrays()):
        name = field.GetAbstractArray(k).GetName()
        if name.endswith("_unit"):
            units[name[:-5]] = field.GetAbstractArray(k).GetValue(0)
    return units


def range_over_time(series_dir, array):
    """The colour range over every frame: the 0.5th to 99.5th percentile of each (magnitude
    for a vector)."""
    lo, hi = float("inf"), float("-inf")
    for name in sorted(f for f in os.listdir(series_dir) if f.endswith(".vtp")):
        values = read(os.path.join(series_dir, name)).GetPointData().GetArray(array)
        if values is None or values.GetNumberOfTuples() == 0:
            continue
        v = vtk_to_numpy(values)
        if v.ndim > 1:
            v = numpy.linalg.norm(v, axis=1)
        a, b = numpy.percentile(v, [0.5, 99.5])
        lo, hi = min(lo, a), max(hi, b)
    if not lo <= hi:
        return 0.0, 1.0
    return (lo, hi) if hi > lo else (lo - 0.5, hi + 0.5)


def main():
    parser = argparse.ArgumentParser(description="Render a fibermps result folder to PNG.")
    parser.add_argument("result", help="a run folder with frames.pvd (and fibers.pvd)")
    parser.add_argument("--array", default="velocity", help="particle array to colour by (default velocity)")
    parser.add_argument("--time", default="last", help="last, first or a time in s (default last)")
    parser.add_argument("--sequence", action="store_true", help="one numbered PNG per time step")
    parser.add_argument("--out", help="folder for the images (default RESULT/images)")
    parser.add_argument("--size", help="image size WIDTHxHEIGHT (default: 1000 high, as wide as the domain needs)")
    parser.add_argument("--range", nargs=2, type=float, metavar=("LO", "HI"), help="colour range of the array")
    args = parser.parse_args()

    frames_pvd = os.path.join(args.result, "frames.pvd")
    if not os.path.isfile(frames_pvd):
        sys.exit("render.py: %s not found (expected a fibermps run folder)" % frames_pvd)
    out_dir = args.out or os.path.join(args.result, "images")
    os.makedirs(out_dir, exist_ok=True)
    units = units_of(first_file(os.path.join(args.result, "frames")))
    bounds = read(first_file(os.path.join(args.result, "frames"))).GetBounds()
    if args.size:
        width, height = (int(v) for v in args.size.lower().split("x"))
    else:  # the domain's shape, with room for the legends on the right
        height = 1000
        width = max(700, int(0.9 * height * (bounds[1] - bounds[0]) / max(bounds[3] - bounds[2], 1e-30)) + 350)

    particles = pv.PVDReader(FileName=frames_pvd)
    times = list(particles.TimestepValues) if particles.TimestepValues else [0.0]
    if args.array not in particles.PointData.keys():
        sys.exit("render.py: the frames have no array %r; they have %s"
                 % (args.array, ", ".join(particles.PointData.keys())))
    view = pv.CreateView("RenderView")
    view.ViewSize = [width, height]
    # Colour at the last step: at t = 0 a fill has no fibers, and colouring an empty array
    # makes ParaView warn that it cannot find its range.
    view.ViewTime = times[-1]
    view.OrientationAxesVisibility = 0
    view.Background = [1, 1, 1]
    try:
        view.UseColorPaletteForBackground = 0
    except AttributeError:
        pass
    shown = pv.Show(particles, view)
    shown.SetRepresentationType("Points")
    shown.PointSize = 3
    vector = particles.PointData[args.array].GetNumberOfComponents() > 1
    pv.ColorBy(shown, ("POINTS", args.array, "Magnitude") if vector else ("POINTS", args.array))
    lut = pv.GetColorTransferFunction(args.array)
    lo, hi = args.range or range_over_time(os.path.join(args.result, "frames"), args.array)
    lut.RescaleTransferFunction(lo, hi)
    lut.AutomaticRescaleRangeMode = "Never"
    bar = pv.GetScalarBar(lut, view)
    bar.Title = args.array + (" magnitude" if vector else "")
    bar.ComponentTitle = "[%s]" % units[args.array] if units.get(args.array, "1") != "1" else ""
    bar.TitleColor = bar.LabelColor = [0, 0, 0]
    shown.SetScalarBarVisibility(view, True)

    fibers_pvd = os.path.join(args.result, "fibers.pvd")
    if os.path.isfile(fibers_pvd):
        fibers = pv.PVDReader(FileName=fibers_pvd)
        fibers.UpdatePipeline(times[-1])
        # Lifted towards the camera (which looks down -z), so the lines lie over the points.
        lifted = pv.Transform(Input=fibers)
        lifted.Transform.Translate = [0.0, 0.0, 0.01 * (bounds[3] - bounds[2])]
        lines = pv.Show(lifted, view)
        lines.SetRepresentationType("Surface")
        lines.LineWidth = 3
        pv.ColorBy(lines, ("CELLS", "a11"))
        flut = pv.GetColorTransferFunction("a11")
        flut.ApplyPreset("Cool to Warm", True)
        flut.RescaleTransferFunction(0.0, 1.0)
        flut.AutomaticRescaleRangeMode = "Never"
        fbar = pv.GetScalarBar(flut, view)
        fbar.Title = "fiber a11 (1: along x)"
        fbar.ComponentTitle = ""
        fbar.TitleColor = fbar.LabelColor = [0, 0, 0]
        fbar.WindowLocation = "Upper Right Corner"
        lines.SetScalarBarVisibility(view, True)

    # The camera: the domain seen from +z, fitted with a margin, in parallel projection.
    view.InteractionMode = "2D"
    view.CameraParallelProjection = 1
    view.ViewTime = times[-1]
    particles.UpdatePipeline(times[-1])
    pv.ResetCamera(view)
    view.CameraParallelScale *= 1.05

    def save(t, name):
        view.ViewTime = t
        pv.Render(view)
        path = os.path.join(out_dir, name)
        pv.SaveScreenshot(path, view, ImageResolution=[width, height])
        print("%s (t = %g s)" % (path, t))

    if args.sequence:
        for k, t in enumerate(times):
            save(t, "%s_%06d.png" % (args.array, k))
    else:
        if args.time == "last":
            t = times[-1]
        elif args.time == "first":
            t = times[0]
        else:
            target = float(args.time)
            t = min(times, key=lambda s: abs(s - target))
        save(t, "%s_t%.6f.png" % (args.array, t))


if __name__ == "__main__":
    main()
