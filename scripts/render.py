#!/usr/bin/python3
"""A PNG of an hvi field output: the pictures in README.md and docs/, and a quick look at a run.

    scripts/render.py OUTPUT [--field NAME] [--component magnitude|x|y|z|N]
        [--time T | --step K] [--view x|y|z|-x|-y|-z|iso|X,Y,Z] [--clip x|y|z] [--range LOW,HIGH]
        [--bodies I,J,...] [--show-eroded] [--flat] [--size W,H] [--zoom F] [--title TEXT] --out PICTURE.png

OUTPUT is a run's output folder or its output.xdmf (docs/output.md). The particles are drawn as
shaded spheres of radius 0.4 h (h their smoothing length, about half a particle spacing), the mesh
as a surface with faint element edges, both coloured by --field through one colour bar: any point
or cell field of the output that the two share by name (plastic_strain, damage, pressure,
von_mises, temperature, density, velocity, ...); a vector is drawn by --component (default its
magnitude). Eroded elements are left out (the `eroded` cell field is not 0) unless --show-eroded.
--bodies draws only the deck's [[body]] entries of those 0-based indices (the `body` field: the
ring without the explosive's products, say); the view fits what is drawn.

--time picks the output nearest T (s), --step the K-th output (from 0; -1, the default, is the
last). --view is the direction the camera looks from (iso: from +x, -y, +z; X,Y,Z: from that
direction, z up; write --view=-1,0,1 when it starts with a minus); the x, y and z views are parallel
projections, so lengths in the picture are to
scale. --clip cuts the model at its centre plane normal to the axis and takes away the half on the
camera's side, whole elements and particles (a section through a Taylor bar's foot or a plate's
crater: --view y --clip y). --zoom magnifies the fitted view. --flat draws unlit colours without
element edges: each pixel then has the colour map's colour of the value it shows, to read values
off a picture.

Prints one line per drawn block (particles/elements drawn, eroded elements hidden), the clip plane,
for the x, y and z views the picture's scale (its centre in the model's coordinates and its height
in metres: a pixel is HEIGHT / H metres), and the time and colour range.
Exit code 0, or 2 on bad input (no such output, an unknown field, a step out of range), with a
message. Needs ParaView's Python modules (Debian's python3-paraview, which scripts/install-deps.sh
installs; pvpython works as well) and, without a display, xvfb-run: with DISPLAY unset the script
runs itself again under a virtual X server of its own.
"""
import argparse
import os
import shutil
import subprocess
import sys

VIEWS = {  # camera position relative to the focal point, and the view-up vector
    "x": ((1, 0, 0), (0, 0, 1)), "-x": ((-1, 0, 0), (0, 0, 1)),
    "y": ((0, 1, 0), (0, 0, 1)), "-y": ((0, -1, 0), (0, 0, 1)),
    "z": ((0, 0, 1), (0, 1, 0)), "-z": ((0, 0, -1), (0, 1, 0)),
    "iso": ((1, -1, 0.8), (0, 0, 1)),
}


def fail(message):
    print(f"render.py: error: {message}", file=sys.stderr)
    sys.stderr.flush()
    os._exit(2)


def pair(text, kind, option):
    try:
        a, b = (kind(v) for v in text.split(","))
    except ValueError:
        fail(f"{option}: expected two comma-separated numbers, got '{text}'")
    return a, b


def parse(argv):
    p = argparse.ArgumentParser(prog="render.py", description=__doc__.split("\n")[0])
    p.add_argument("output", help="a run's output folder or its output.xdmf")
    p.add_argument("--field", default="plastic_strain")
    p.add_argument("--component", default="magnitude")
    p.add_argument("--time", type=float)
    p.add_argument("--step", type=int, default=-1)
    p.add_argument("--view", default="iso")
    p.add_argument("--clip", choices=["x", "y", "z"])
    p.add_argument("--range")
    p.add_argument("--bodies")
    p.add_argument("--show-eroded", action="store_true")
    p.add_argument("--flat", action="store_true")
    p.add_argument("--size", default="1200,800")
    p.add_argument("--zoom", type=float, default=1.0)
    p.add_argument("--title")
    p.add_argument("--out", required=True)
    try:
        return p.parse_args(argv)
    except SystemExit as stop:  # argparse's usage errors: exit 2 as every bad input
        os._exit(2 if stop.code else 0)


def xdmf_path(output):
    path = os.path.join(output, "output.xdmf") if os.path.isdir(output) else output
    if not os.path.isfile(path):
        fail(f"{output}: no output.xdmf there (give a run's output folder or its output.xdmf)")
    # ParaView's XDMF reader resolves the HDF5 files against the XDMF file's folder.
    return os.path.abspath(path)


def component_index(component, option="--component"):
    names = {"magnitude": -1, "x": 0, "y": 1, "z": 2}
    if component in names:
        return names[component]
    try:
        return int(component)
    except ValueError:
        fail(f"{option}: expected magnitude, x, y, z or a component number, got '{component}'")


def under_virtual_display(args):
    """Runs this script again under Xvfb when there is no display, and exits with its code."""
    if os.environ.get("DISPLAY") or os.environ.get("HVI_RENDER_XVFB"):
        return
    width, height = pair(args.size, int, "--size")
    if not shutil.which("xvfb-run"):
        fail("no display (DISPLAY is unset) and no xvfb-run to make one (Debian: apt-get install xvfb)")
    # -noreset: Xvfb otherwise resets when its last client leaves, and ParaView, which connects
    # more than once, can find no display during the reset.
    command = ["xvfb-run", "-a", "-s", f"-screen 0 {max(width, 1280)}x{max(height, 1024)}x24 -noreset",
               sys.executable, os.path.abspath(__file__)] + sys.argv[1:]
    sys.stdout.flush()
    code = subprocess.call(command, env=dict(os.environ, HVI_RENDER_XVFB="1"))
    os._exit(code)


def camera_direction(text):
    """--view: a named view, or X,Y,Z, the direction from the model to the camera (z up)."""
    if text in VIEWS:
        return VIEWS[text]
    try:
        towards = tuple(float(v) for v in text.split(","))
    except ValueError:
        towards = ()
    if len(towards) != 3 or not any(towards):
        fail(f"--view: expected one of {', '.join(VIEWS)} or a direction X,Y,Z, got '{text}'")
    horizontal = abs(towards[0]) + abs(towards[1])
    return towards, ((0, 0, 1) if horizontal > 1e-6 * abs(towards[2]) else (0, 1, 0))


def time_label(time):
    """t in the unit that suits it: us for an impact, ms or s for slower runs (Sedov's t = 0.3)."""
    if abs(time) < 1e-3:
        return f"t = {time * 1e6:.1f} us"
    if abs(time) < 1.0:
        return f"t = {time * 1e3:.2f} ms"
    return f"t = {time:.3g} s"


def main(argv=None):
    args = parse(argv)
    under_virtual_display(args)
    path = xdmf_path(args.output)
    width, height = pair(args.size, int, "--size")
    if width < 16 or height < 16 or width > 8192 or height > 8192:
        fail(f"--size: {width},{height} pixels is outside 16-8192")
    if args.zoom <= 0:
        fail(f"--zoom: must be positive, got {args.zoom}")
    component = component_index(args.component)
    try:
        from paraview import simple as pv
        from paraview import servermanager
    except ImportError:
        fail("needs ParaView's Python modules (Debian: apt-get install python3-paraview, or run it with pvpython)")

    # One reader per grid ("particles", "mesh"), so that each gets its own representation. The
    # XDMF reader lists a grid once per output time, as "mesh", "mesh[1]", "mesh[2]", ...
    probe = pv.XDMFReader(FileNames=[path])
    probe.UpdatePipelineInformation()
    listed = list(probe.GetProperty("GridInfo"))[0::2]
    pv.Delete(probe)
    names = sorted({g.split("[")[0] for g in listed}, key=lambda g: g != "mesh")
    if not names:
        fail(f"{path}: no grids in it")
    readers = {}
    for name in names:
        reader = pv.XDMFReader(FileNames=[path])
        reader.GridStatus = [g for g in listed if g.split("[")[0] == name]
        reader.UpdatePipelineInformation()
        readers[name] = reader
    any_reader = next(iter(readers.values()))
    times = list(any_reader.TimestepValues) or [0.0]
    if args.time is not None:
        time = min(times, key=lambda t: abs(t - args.time))
    else:
        if not -len(times) <= args.step < len(times):
            fail(f"--step: the run has outputs 0-{len(times) - 1}")
        time = times[args.step]

    view = pv.CreateView("RenderView")
    view.ViewSize = [width, height]
    view.ViewTime = time
    view.Background = [1, 1, 1]
    if hasattr(view, "UseColorPaletteForBackground"):
        view.UseColorPaletteForBackground = 0
    view.OrientationAxesVisibility = 1
    towards, up = camera_direction(args.view)
    view.CameraParallelProjection = 1 if args.view in VIEWS and args.view != "iso" else 0

    bodies = None
    if args.bodies:
        try:
            bodies = sorted({int(v) for v in args.bodies.split(",")})
        except ValueError:
            fail(f"--bodies: expected 0-based body indices I,J,..., got '{args.bodies}'")
        if len(bodies) != bodies[-1] - bodies[0] + 1:  # one Threshold takes a range
            fail(f"--bodies: give consecutive indices (a range), got '{args.bodies}'")
    # What is drawn of each grid: its data, without eroded elements, of the chosen bodies.
    selected, hidden = {}, {}
    for name, reader in readers.items():
        reader.UpdatePipeline(time)
        source, hidden[name] = reader, 0
        if name == "mesh" and "eroded" in reader.CellData.keys() and not args.show_eroded:
            if reader.CellData["eroded"].GetRange()[1] > 0:
                cells_before = reader.GetDataInformation().GetNumberOfCells()
                source = pv.Threshold(Input=source, Scalars=["CELLS", "eroded"])
                source.LowerThreshold, source.UpperThreshold = 0, 0
                source.UpdatePipeline(time)
                hidden[name] = cells_before - source.GetDataInformation().GetNumberOfCells()
        if bodies is not None:
            association = "POINTS" if name == "particles" else "CELLS"
            source = pv.Threshold(Input=source, Scalars=[association, "body"])
            source.LowerThreshold, source.UpperThreshold = bodies[0], bodies[-1]
            source.UpdatePipeline(time)
        selected[name] = source
    if bodies is not None and not any(s.GetDataInformation().GetNumberOfPoints() for s in selected.values()):
        fail(f"--bodies: no particle or element of bodies {args.bodies} at t = {time:.6g} s")

    # The bounds of what is drawn at this time: the clip planes and the camera are set from them.
    bounds = [float("inf"), float("-inf")] * 3
    for source in selected.values():
        b = source.GetDataInformation().GetBounds()
        for axis in range(3):
            bounds[2 * axis] = min(bounds[2 * axis], b[2 * axis])
            bounds[2 * axis + 1] = max(bounds[2 * axis + 1], b[2 * axis + 1])
    centre = [0.5 * (bounds[2 * a] + bounds[2 * a + 1]) for a in range(3)]

    field = args.field
    available = set()
    for reader in readers.values():
        available |= set(reader.PointData.keys()) | set(reader.CellData.keys())
    if field not in available:
        fail(f"--field: '{field}' is not in {path} (it has: {', '.join(sorted(available))})")
    lut = pv.GetColorTransferFunction(field)
    lut.ApplyPreset("Viridis (matplotlib)", True)
    lut.VectorMode = "Magnitude" if component < 0 else "Component"
    if component >= 0:
        lut.VectorComponent = component
    low, high = float("inf"), float("-inf")

    for name, source in selected.items():
        eroded_hidden = hidden[name]
        if args.clip:
            axis = "xyz".index(args.clip)
            normal = [0.0, 0.0, 0.0]
            # Take away the half between the camera and the plane, so the cut face looks at the
            # camera (Clip with Invert keeps the side the normal points away from).
            normal[axis] = 1.0 if towards[axis] >= 0 else -1.0
            # Crinkle: whole cells, so each drawn element shows its own value and its own edges.
            source = pv.Clip(Input=source, ClipType="Plane", Crinkleclip=1)
            source.ClipType.Origin = centre
            source.ClipType.Normal = normal
            source.Invert = 1
            if name == names[0]:
                print(f"render.py: clip: kept {args.clip} {'<' if normal[axis] > 0 else '>'} {centre[axis]:.9g} m")
        source.UpdatePipeline(time)
        display = pv.Show(source, view)
        info = source.GetDataInformation()
        association = None
        if field in source.PointData.keys():
            association = "POINTS"
            array = source.PointData[field]
        elif field in source.CellData.keys():
            association = "CELLS"
            array = source.CellData[field]
        if association:
            pv.ColorBy(display, (association, field))
            data_range = array.GetRange(component)
            low, high = min(low, data_range[0]), max(high, data_range[1])
        else:
            display.AmbientColor = display.DiffuseColor = [0.75, 0.75, 0.75]
        if args.flat:
            display.Ambient, display.Diffuse, display.Specular = 1.0, 0.0, 0.0
        if name == "particles":
            display.SetRepresentationType("Point Gaussian")
            display.ShaderPreset = "Plain circle" if args.flat else "Sphere"
            display.ScaleByArray = 1
            display.SetScaleArray = ["POINTS", "smoothing_length"]
            display.UseScaleFunction = 0
            display.GaussianRadius = 0.4
            print(f"render.py: particles: {info.GetNumberOfPoints()} drawn")
        else:
            display.SetRepresentationType("Surface" if args.flat else "Surface With Edges")
            display.EdgeColor = [0.25, 0.25, 0.25]
            if hasattr(display, "EdgeOpacity"):
                display.EdgeOpacity = 0.3
            print(f"render.py: {name}: {info.GetNumberOfCells()} elements drawn, {eroded_hidden} eroded hidden")

    if args.range:
        low, high = pair(args.range, float, "--range")
    if low > high:  # a field no drawn block has (only in eroded elements, say)
        low, high = 0.0, 1.0
    if high <= low:
        high = low + max(abs(low) * 1e-6, 1e-30)
    lut.RescaleTransferFunction(low, high)
    bar = pv.GetScalarBar(lut, view)
    bar.Title = field if component < 0 else f"{field} {args.component}"
    bar.ComponentTitle = ""
    bar.TitleColor = bar.LabelColor = [0, 0, 0]
    bar.WindowLocation = "Upper Right Corner"
    bar.Visibility = 1

    label = pv.Text(Text=(args.title + "\n" if args.title else "") + time_label(time))
    text = pv.Show(label, view)
    text.Color = [0, 0, 0]
    text.WindowLocation = "Upper Left Corner"
    text.FontSize = 16
    text.Justification = "Left"

    camera = view.GetActiveCamera()
    norm = sum(c * c for c in towards) ** 0.5
    camera.SetFocalPoint(*centre)
    camera.SetPosition(*(centre[i] + towards[i] / norm for i in range(3)))
    camera.SetViewUp(*up)
    view.ResetCamera(False)
    camera.Zoom(args.zoom)
    if view.CameraParallelProjection:
        print(f"render.py: scale: centre {' '.join(f'{c:.9g}' for c in camera.GetFocalPoint())}, "
              f"height {2 * camera.GetParallelScale():.9g} m over {height} pixels")
    pv.SaveScreenshot(args.out, view, ImageResolution=[width, height], TransparentBackground=0)
    print(f"render.py: {args.out}: {field} at t = {time:.6g} s, colour range {low:.6g} to {high:.6g}")
    sys.stdout.flush()
    # Leave without ParaView's teardown: under Xvfb it raises a GLXBadContext X error while closing
    # the render window and turns a written picture into exit code 1.
    os._exit(0)


if __name__ == "__main__":
    main()
