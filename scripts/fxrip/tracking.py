"""A fragment's translational and rotational velocity from a sequence of radiographs (thesis 5.5):
each image enhanced (5.5.1) and aligned onto the first (5.5.2), the fragment's outline found from a
picked point, and every consecutive pair matched (5.5.3)."""
import csv
import os
from dataclasses import dataclass, field

import numpy as np

from fxrip import alignment, enhance, matching, outline
from fxrip.images import read_grey, to_uint8, write_png

COLUMNS = ["frame_a", "frame_b", "time_a", "time_b", "x_a", "y_a", "x_b", "y_b", "vx", "vy", "speed",
           "rotation_deg", "angle_deg", "angular_velocity", "matching_error_px", "evaluations", "method"]


@dataclass
class Options:
    denoise: str = "nlm"            # "nlm", "gaussian" or "none" (5.5.1)
    strength: float = 30.0          # the denoising strength (enhance.denoise)
    c2: float = 35.0                # Canny's upper threshold; c1 = 0.5 c2 (5.5.1)
    min_area: float = 50.0          # smallest closed outline considered, px^2 (rejects noise)
    refine_refs: float = 0.0        # > 0: snap each reference point to the marker within this radius
    points: int = 60                # outline discretisation N (the thesis suggests N >= 30)
    oversample: int = 8             # PMA start points per triangle (matching.point_matching)
    bms_step: float = 0.4           # BMS step, degrees
    coarse_step: float = 10.0       # NR+'s coarse BMS step, degrees
    start_guess: str = "bracket"    # NR+'s start: "bracket" or "previous"
    nr: dict = field(default_factory=dict)  # newton_raphson's delta, relaxation, iterations
    aligned_dir: str = ""           # where to write the aligned, denoised images (empty: nowhere)


def prepare(frame, target_refs, shape, options):
    """The frame's image denoised and aligned onto the reference frame (8 bits), and the reference
    points used. Denoising comes first, on the raw pixels, whose noise is uncorrelated; the
    resampling of the alignment would spread it over neighbours."""
    image = read_grey(frame.image)
    refs = frame.refs
    if options.refine_refs > 0:
        refs = np.array([alignment.refine_marker(image, p, options.refine_refs) for p in refs])
    image8 = enhance.denoise(to_uint8(image), options.denoise, options.strength)
    if target_refs is None:
        return image8, refs
    matrix = alignment.affine_from_points(refs, target_refs)
    return alignment.warp(image8, matrix, shape), refs


@dataclass
class Shape:
    """A fragment in one frame, in pixels of the reference frame with y up (so that angles are
    counter-clockwise as seen on the image): the centre of area of its outline, the star-convex
    outline and the area."""
    centre: np.ndarray
    star: np.ndarray
    area: float


def shape_of(outline_down):
    up = outline_down * [1.0, -1.0]
    centre = outline.area_centroid(up)
    return Shape(centre, outline.star_convex(up, centre), abs(outline.signed_area(up)))


def find_shapes(frames, picks, options):
    """The fragment's shape in every frame: from the pick in each frame, or, with one pick, in later
    frames from the predicted centre (the last centre moved by the last displacement) and area."""
    shapes = []
    target_refs, shape = None, None
    for number, frame in enumerate(frames):
        image8, refs = prepare(frame, target_refs, shape, options)
        if number == 0:
            target_refs, shape = refs, image8.shape
        if options.aligned_dir:
            name = os.path.splitext(os.path.basename(frame.image))[0] + "_aligned.png"
            write_png(os.path.join(options.aligned_dir, name), image8)
        edges = enhance.closed_edges(enhance.edges(image8, options.c2))
        if number < len(picks):
            found = outline.outline_at(edges, picks[number], options.min_area, f"{frame.image} (--pick {number + 1})")
        else:
            last = shapes[-1].centre
            moved = last - shapes[-2].centre if len(shapes) > 1 else np.zeros(2)
            predicted = (last + moved) * [1.0, -1.0]
            found = outline.outline_like(edges, predicted, shapes[-1].area, options.min_area, frame.image)
        shapes.append(shape_of(found))
    return shapes


def match_pair(a, b, method, options, previous):
    if method == "pma":
        return matching.point_matching(a.star, a.centre, b.star, b.centre, options.points, options.oversample)
    error = matching.NearestNeighbourError(a.star, a.centre, b.star, b.centre, options.points)
    return matching.nearest_neighbour(error, method, previous=previous, start_guess=options.start_guess,
                                      bms_step=options.bms_step, coarse_step=options.coarse_step, nr_options=options.nr)


def track(frames, scale, picks, options, methods):
    """For each method ("pma", "bms", "nr", "nrplus", 5.5.3), one row (COLUMNS) per consecutive pair:
    positions of the centre of area in metres (x right, y up, from the reference frame's top-left
    pixel), the translational velocity (m/s, from the centres' displacement over the interframe
    time, 5.5.3), the rotation from the earlier to the later image and the angle since the first
    (degrees, counter-clockwise), the angular velocity (rad/s) and the matching error (5.5.4)."""
    shapes = find_shapes(frames, picks, options)
    rows = []
    for method in methods:
        angle, previous = 0.0, None
        for k in range(len(frames) - 1):
            a, b = shapes[k], shapes[k + 1]
            dt = frames[k + 1].time - frames[k].time
            match = match_pair(a, b, method, options, previous)
            previous = match.angle
            angle += match.angle
            velocity = (b.centre - a.centre) * scale / dt
            rows.append({"frame_a": k, "frame_b": k + 1, "time_a": frames[k].time, "time_b": frames[k + 1].time,
                         "x_a": a.centre[0] * scale, "y_a": a.centre[1] * scale,
                         "x_b": b.centre[0] * scale, "y_b": b.centre[1] * scale,
                         "vx": velocity[0], "vy": velocity[1], "speed": float(np.linalg.norm(velocity)),
                         "rotation_deg": match.angle, "angle_deg": angle,
                         "angular_velocity": float(np.radians(match.angle) / dt),
                         "matching_error_px": match.error, "evaluations": match.evaluations, "method": method})
    return rows


def write_csv(path, rows):
    with open(path, "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=COLUMNS)
        writer.writeheader()
        for row in rows:
            writer.writerow({k: (f"{v:.9g}" if isinstance(v, float) else v) for k, v in row.items()})
