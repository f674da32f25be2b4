"""The command line (fxrip.py): track, align and alignment-error. Bad input ends with a message
naming the file or option and exit code 2."""
import argparse
import csv
import json
import os
import sys

import numpy as np

from fxrip import alignment, tracking
from fxrip.errors import InputError
from fxrip.images import read_grey, write_png
from fxrip.matching import NR_DELTA
from fxrip.sequence import (Frame, check_scale, check_times, parse_point, read_refs_file, read_sequence,
                            refs_per_image)


def _points(texts, option):
    return [parse_point(t, option) for t in texts]


def _positive(kind):
    def convert(text):
        value = kind(text)
        if not value > 0:
            raise argparse.ArgumentTypeError(f"must be positive, got {text}")
        return value
    return convert


def _add_track(commands):
    p = commands.add_parser("track", help="a fragment's velocities from a sequence of images",
                            description="Translational and rotational velocity of one fragment from consecutive "
                                        "images (thesis 5.5). Give --sequence, or --images with --times, --scale and "
                                        "--refs or --refs-file.")
    p.add_argument("--sequence", help="JSON sequence file (fxrip/sequence.py): images, times, scale, reference points")
    p.add_argument("--images", nargs="+", help="8- or 16-bit greyscale PNGs, in time order")
    p.add_argument("--times", nargs="+", type=float, help="time of each image, seconds")
    p.add_argument("--scale", type=float, help="metres per pixel in the first image")
    p.add_argument("--refs", nargs="+", help="reference points x,y: 3 per image (aligned onto the first), or 3 for all")
    p.add_argument("--refs-file", help="CSV of reference points, a row x1,y1,x2,y2,x3,y3 per image")
    p.add_argument("--pick", nargs="+", required=True,
                   help="x,y in or on the fragment in the first (aligned) image, or one per image")
    p.add_argument("--method", nargs="+", choices=["pma", "bms", "nr", "nrplus"], default=["nrplus"],
                   help="one or more matching methods (5.5.3); each gives its rows, the images are read once")
    p.add_argument("--points", type=_positive(int), default=60, help="outline discretisation N (default 60)")
    p.add_argument("--oversample", type=_positive(int), default=8, help="PMA start points per triangle (default 8)")
    p.add_argument("--denoise", choices=["nlm", "gaussian", "none"], default="nlm")
    p.add_argument("--strength", type=float, default=30.0,
                   help="denoising strength: NLM noise level in grey levels (0-100), Gaussian kernel side in px")
    p.add_argument("--c2", type=_positive(float), default=35.0, help="Canny upper threshold, c1 = 0.5 c2 (20-50)")
    p.add_argument("--min-area", type=_positive(float), default=50.0, help="smallest outline considered, px^2")
    p.add_argument("--refine-refs", type=float, default=0.0, metavar="RADIUS",
                   help="snap each reference point to the dark marker within RADIUS px")
    p.add_argument("--bms-step", type=_positive(float), default=0.4, help="BMS angle step, degrees")
    p.add_argument("--coarse-step", type=_positive(float), default=10.0, help="NR+ coarse BMS step, degrees")
    p.add_argument("--start-guess", choices=["bracket", "previous"], default="bracket", help="NR+ start angle")
    p.add_argument("--nr-delta", type=_positive(float), default=NR_DELTA,
                   help="NR difference step (5.5.11), degrees (default 2.865 = 0.05 rad)")
    p.add_argument("--nr-relaxation", type=_positive(float), default=0.5, help="NR relaxation c (5.5.10)")
    p.add_argument("--nr-iterations", type=_positive(int), default=20, help="NR iterations at most")
    p.add_argument("--aligned-dir", help="write the denoised, aligned images here")
    p.add_argument("--out", required=True, help="CSV, a row per image pair")


def _add_align(commands):
    p = commands.add_parser("align", help="align an image onto reference points (affine, 5.5.2)")
    p.add_argument("--image", required=True, help="8- or 16-bit greyscale PNG")
    p.add_argument("--refs", nargs=3, required=True, help="the three reference points x,y in the image")
    p.add_argument("--target-refs", nargs=3, required=True, help="where they go: x,y in the reference frame")
    p.add_argument("--shape", help="rows,columns of the output (default: the input's)")
    p.add_argument("--refine-refs", type=float, default=0.0, metavar="RADIUS",
                   help="snap each of --refs to the dark marker within RADIUS px")
    p.add_argument("--out", required=True, help="aligned PNG (the input's bit depth)")
    p.add_argument("--matrix-out", help="JSON with the 2x3 matrix [A | B] of (5.5.1) and the points used")


def _add_alignment_error(commands):
    p = commands.add_parser("alignment-error", help="estimate the alignment error of inaccurate reference points",
                            description="The thesis's study of Fig. 5.13 (5.5.2): each reference point perturbed at "
                                        "random within --radius, the mismatch alignment's error at each grid point.")
    p.add_argument("--refs", nargs=3, required=True, help="the three reference points x,y")
    p.add_argument("--radius", type=_positive(float), default=5.0, help="picking accuracy, px (default 5)")
    p.add_argument("--samples", type=_positive(int), default=40, help="perturbed points per reference point (40)")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--image", help="take the region from this image's size")
    p.add_argument("--region", help="x0,y0,x1,y1 of the grid (default: the image, else the points' bounding box)")
    p.add_argument("--grid", default="15,12", help="grid points nx,ny (default 15,12, as Fig. 5.13B)")
    p.add_argument("--out", required=True, help="CSV, a row per grid point")


def _frames(args):
    if args.sequence:
        if args.images or args.times or args.scale or args.refs or args.refs_file:
            raise InputError("--sequence: give either --sequence or --images/--times/--scale/--refs, not both")
        return read_sequence(args.sequence)
    if not args.images:
        raise InputError("--images: no images (or give --sequence)")
    if not args.times or len(args.times) != len(args.images):
        raise InputError(f"--times: expected one time per image ({len(args.images)}), "
                         f"got {len(args.times or [])}")
    scale = check_scale(args.scale, "--scale")
    if bool(args.refs) == bool(args.refs_file):
        raise InputError("--refs: give the reference points with either --refs or --refs-file")
    if args.refs:
        refs = refs_per_image(_points(args.refs, "--refs"), len(args.images), "--refs")
    else:
        refs = read_refs_file(args.refs_file, len(args.images))
    frames = [Frame(i, t, r) for i, t, r in zip(args.images, args.times, refs)]
    return check_times(frames, "--times"), scale


def run_track(args):
    frames, scale = _frames(args)
    picks = _points(args.pick, "--pick")
    if len(picks) not in (1, len(frames)):
        raise InputError(f"--pick: expected 1 point or one per image ({len(frames)}), got {len(picks)}")
    if args.aligned_dir:
        os.makedirs(args.aligned_dir, exist_ok=True)
    options = tracking.Options(
        denoise=args.denoise, strength=args.strength, c2=args.c2, min_area=args.min_area,
        refine_refs=args.refine_refs, points=args.points, oversample=args.oversample,
        bms_step=args.bms_step, coarse_step=args.coarse_step, start_guess=args.start_guess,
        nr={"delta": args.nr_delta, "relaxation": args.nr_relaxation, "iterations": args.nr_iterations},
        aligned_dir=args.aligned_dir or "")
    rows = tracking.track(frames, scale, picks, options, args.method)
    tracking.write_csv(args.out, rows)
    for row in rows:
        print(f"{row['method']} {row['frame_a']}->{row['frame_b']}: v = ({row['vx']:.1f}, {row['vy']:.1f}) m/s, "
              f"rotation {row['rotation_deg']:.2f} deg, omega {row['angular_velocity']:.1f} rad/s, "
              f"eps_m {row['matching_error_px']:.2f} px")
    print(f"fxrip: {len(rows)} rows ({len(frames) - 1} pairs, {' '.join(args.method)}) written to {args.out}")


def run_align(args):
    image = read_grey(args.image)
    refs = np.array(_points(args.refs, "--refs"))
    target = np.array(_points(args.target_refs, "--target-refs"))
    if args.refine_refs > 0:
        refs = np.array([alignment.refine_marker(image, p, args.refine_refs) for p in refs])
    shape = image.shape
    if args.shape:
        rows_columns = parse_point(args.shape, "--shape")
        if np.any(rows_columns < 1):
            raise InputError(f"--shape: {args.shape!r} is not rows,columns")
        shape = tuple(int(v) for v in rows_columns)
    matrix = alignment.affine_from_points(refs, target)
    bits = 16 if read_bits(args.image) == 16 else 8
    aligned = alignment.warp(image.astype(np.float32), matrix, shape)
    write_png(args.out, aligned, bits)
    if args.matrix_out:
        with open(args.matrix_out, "w") as f:
            json.dump({"matrix": matrix.tolist(), "refs": refs.tolist(), "target_refs": target.tolist()}, f, indent=1)
    print(f"fxrip: {args.image} aligned to {args.out}; x' = A x + B with [A | B] = {np.round(matrix, 6).tolist()}")


def read_bits(path):
    """8 or 16, from the PNG header's bit depth (byte 24)."""
    with open(path, "rb") as f:
        header = f.read(25)
    return header[24] if len(header) == 25 else 8


def _grid(args, refs):
    if args.region:
        values = args.region.split(",")
        try:
            x0, y0, x1, y1 = (float(v) for v in values)
        except ValueError:
            raise InputError(f"--region: {args.region!r} is not x0,y0,x1,y1") from None
    elif args.image:
        rows, columns = read_grey(args.image).shape
        x0, y0, x1, y1 = 0.0, 0.0, columns - 1.0, rows - 1.0
    else:
        (x0, y0), (x1, y1) = refs.min(axis=0), refs.max(axis=0)
    counts = parse_point(args.grid, "--grid")
    if np.any(counts < 2) or np.any(counts != np.round(counts)):
        raise InputError(f"--grid: {args.grid!r} is not two whole numbers of at least 2")
    if not (x1 > x0 and y1 > y0):
        raise InputError(f"--region: empty region {x0:g},{y0:g},{x1:g},{y1:g}")
    xs, ys = np.meshgrid(np.linspace(x0, x1, int(counts[0])), np.linspace(y0, y1, int(counts[1])))
    return np.column_stack([xs.ravel(), ys.ravel()])


def run_alignment_error(args):
    refs = np.array(_points(args.refs, "--refs"))
    alignment.affine_from_points(refs, refs)  # rejects collinear points
    points = _grid(args, refs)
    offsets = alignment.perturbations(args.samples, args.radius, np.random.default_rng(args.seed))
    single, superposition = alignment.single_point_study(refs, offsets, points)
    mean, std, largest = alignment.combination_study(refs, offsets, points)
    inside = alignment.inside_triangle(refs, points)
    with open(args.out, "w", newline="") as f:
        writer = csv.writer(f)
        writer.writerow(["x", "y", "inside", "mean_ref1", "mean_ref2", "mean_ref3", "superposition", "mean", "std", "max"])
        for k, p in enumerate(points):
            writer.writerow([f"{p[0]:.6g}", f"{p[1]:.6g}", int(inside[k])] +
                            [f"{v:.6g}" for v in (*single[k], superposition[k], mean[k], std[k], largest[k])])
    print(f"fxrip: alignment error for reference points picked within {args.radius:g} px "
          f"({args.samples}^3 = {args.samples ** 3} combinations), {len(points)} grid points -> {args.out}")
    for label, selection in (("inside the reference triangle", inside), ("outside", ~inside)):
        if selection.any():
            print(f"  {label}: mean {mean[selection].mean():.2f} px (up to {mean[selection].max():.2f}), "
                  f"std up to {std[selection].max():.2f} px, max {largest[selection].max():.2f} px")


def _add_gui(commands):
    p = commands.add_parser("gui", help="the FXRIP window: sliders, picking, tracking (thesis Fig. 5.6)")
    p.add_argument("--sequence", required=True, help="JSON sequence file, as for track")
    p.add_argument("--pick", help="x,y of the fragment in the first image, as if clicked")
    p.add_argument("--track", action="store_true", help="press Track at once (with --pick)")
    p.add_argument("--screenshot", help="save the window as a PNG and close it (tests, under Xvfb)")


def run_gui(args):
    frames, scale = read_sequence(args.sequence)
    pick = parse_point(args.pick, "--pick") if args.pick else None
    if args.track and pick is None:
        raise InputError("--track needs --pick (the fragment to track)")
    try:
        from fxrip import gui
    except ImportError as error:
        raise InputError(f"the window needs Tk: {error} (Debian: apt-get install python3-tk)") from None
    try:
        window = gui.run(frames, scale, tracking.Options(), pick, args.track, args.screenshot)
    except gui.tk.TclError as error:
        raise InputError(f"cannot open the window: {error} (no X display? run under xvfb-run)") from None
    if args.track:
        for row in window.rows:
            print(f"{row['method']} {row['frame_a']}->{row['frame_b']}: v = ({row['vx']:.1f}, {row['vy']:.1f}) m/s, "
                  f"rotation {row['rotation_deg']:.2f} deg")


def main(argv=None):
    parser = argparse.ArgumentParser(prog="fxrip.py", description="Fragment velocities from flash X-ray images "
                                     "(thesis chapter 5.5). Exit code 2 on bad input.")
    commands = parser.add_subparsers(dest="command", required=True)
    _add_track(commands)
    _add_align(commands)
    _add_alignment_error(commands)
    _add_gui(commands)
    args = parser.parse_args(argv)
    try:
        {"track": run_track, "align": run_align, "alignment-error": run_alignment_error,
         "gui": run_gui}[args.command](args)
    except InputError as error:
        print(f"fxrip.py {args.command}: error: {error}", file=sys.stderr)
        return 2
    return 0
