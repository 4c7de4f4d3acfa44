"""Render a fibermps result folder to PNG with ParaView (pvpython).

Particles are drawn as points coloured by one array, the fibers on top as lines coloured
by their orientation (a11 = cos^2 of the angle from x: 1 along x, 0 along y). The camera
is fitted to the domain, the colour range spans every time step, and the legends carry the
units the frames state (field data "<array>_unit").

    xvfb-run -a pvpython tools/paraview/render.py out/t_bifurcation [--array pressure]
        [--time last|first|T] [--sequence] [--out DIR] [--size 1600x900]

--sequence writes one numbered PNG per time step (for an animation); otherwise one image
at --time (default: the last step). Images go to DIR (default: RESULT/images).
"""
import argparse
import os
import sys

from paraview import simple as pv
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader


def first_file(series_dir):
    files = sorted(f for f in os.listdir(series_dir) if f.endswith(".vtp"))
    if not files:
        sys.exit("render.py: no .vtp files in %s" % series_dir)
    return os.path.join(series_dir, files[0])


def units_of(vtp):
    """{array name: unit} from a frame's field data."""
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(vtp)
    reader.Update()
    field = reader.GetOutput().GetFieldData()
    units = {}
    for k in range(field.GetNumberOfArrays()):
        name = field.GetAbstractArray(k).GetName()
        if name.endswith("_unit"):
            units[name[:-5]] = field.GetAbstractArray(k).GetValue(0)
    return units


def range_over_time(source, association, array, component, times):
    lo, hi = float("inf"), float("-inf")
    for t in times:
        source.UpdatePipeline(t)
        data = source.PointData if association == "POINTS" else source.CellData
        if array not in data.keys():
            continue
        r = data[array].GetRange(component)
        lo, hi = min(lo, r[0]), max(hi, r[1])
    return (lo, hi) if lo <= hi else (0.0, 1.0)


def main():
    parser = argparse.ArgumentParser(description="Render a fibermps result folder to PNG.")
    parser.add_argument("result", help="a run folder with frames.pvd (and fibers.pvd)")
    parser.add_argument("--array", default="velocity", help="particle array to colour by (default velocity)")
    parser.add_argument("--time", default="last", help="last, first or a time in s (default last)")
    parser.add_argument("--sequence", action="store_true", help="one numbered PNG per time step")
    parser.add_argument("--out", help="folder for the images (default RESULT/images)")
    parser.add_argument("--size", default="1600x900", help="image size WIDTHxHEIGHT")
    args = parser.parse_args()

    frames_pvd = os.path.join(args.result, "frames.pvd")
    if not os.path.isfile(frames_pvd):
        sys.exit("render.py: %s not found (expected a fibermps run folder)" % frames_pvd)
    width, height = (int(v) for v in args.size.lower().split("x"))
    out_dir = args.out or os.path.join(args.result, "images")
    os.makedirs(out_dir, exist_ok=True)
    units = units_of(first_file(os.path.join(args.result, "frames")))

    particles = pv.PVDReader(FileName=frames_pvd)
    times = list(particles.TimestepValues) if particles.TimestepValues else [0.0]
    if args.array not in particles.PointData.keys():
        sys.exit("render.py: the frames have no array %r; they have %s"
                 % (args.array, ", ".join(particles.PointData.keys())))
    view = pv.CreateView("RenderView")
    view.ViewSize = [width, height]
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
    component = -1 if vector else 0
    pv.ColorBy(shown, ("POINTS", args.array, "Magnitude") if vector else ("POINTS", args.array))
    lut = pv.GetColorTransferFunction(args.array)
    lo, hi = range_over_time(particles, "POINTS", args.array, component, times)
    lut.RescaleTransferFunction(lo, hi)
    lut.AutomaticRescaleRangeMode = "Never"
    bar = pv.GetScalarBar(lut, view)
    bar.Title = args.array + (" |.|" if vector else "")
    bar.ComponentTitle = "[%s]" % units[args.array] if args.array in units else ""
    bar.TitleColor = bar.LabelColor = [0, 0, 0]
    shown.SetScalarBarVisibility(view, True)

    fibers_pvd = os.path.join(args.result, "fibers.pvd")
    if os.path.isfile(fibers_pvd):
        fibers = pv.PVDReader(FileName=fibers_pvd)
        lines = pv.Show(fibers, view)
        lines.SetRepresentationType("Surface")
        lines.LineWidth = 3
        pv.ColorBy(lines, ("CELLS", "a11"))
        flut = pv.GetColorTransferFunction("a11")
        flut.ApplyPreset("Cool to Warm", True)
        flut.RescaleTransferFunction(0.0, 1.0)
        flut.AutomaticRescaleRangeMode = "Never"
        fbar = pv.GetScalarBar(flut, view)
        fbar.Title = "fiber a11 (1: along x)"
        fbar.ComponentTitle = "[1]"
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
