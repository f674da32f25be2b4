"""The inputs of a track: images, their times, the pixel scale and the reference markers.

A sequence file (JSON) holds them all, so that images from any source plug in (an experiment's
exposures, synthetic.py, later hvi's own radiograph renderer):

    {"pixel_scale": 2.5e-4,                       # metres per pixel in the reference (first) frame
     "frames": [{"image": "frame_00.png",         # relative to the sequence file
                 "time": 0.0,                     # seconds
                 "refs": [[x, y], [x, y], [x, y]]}, ...]}   # the three markers, pixels of that image

The same can be given on the command line (--images, --times, --scale, --refs or --refs-file)."""
import csv
import json
import math
import os
from dataclasses import dataclass

import numpy as np

from fxrip.errors import InputError


@dataclass
class Frame:
    image: str
    time: float
    refs: np.ndarray  # (3, 2) reference marker positions in this image's pixels


def parse_point(text, option):
    """'x,y' as a float pair; InputError naming the option otherwise."""
    parts = text.split(",")
    try:
        if len(parts) != 2:
            raise ValueError
        x, y = float(parts[0]), float(parts[1])
    except ValueError:
        raise InputError(f"{option}: {text!r} is not a point x,y") from None
    if not (math.isfinite(x) and math.isfinite(y)):
        raise InputError(f"{option}: {text!r} is not a finite point")
    return np.array([x, y])


def check_scale(scale, where):
    if not (isinstance(scale, (int, float)) and math.isfinite(scale) and scale > 0):
        raise InputError(f"{where}: the pixel scale must be a positive number of metres per pixel, got {scale!r}")
    return float(scale)


def check_times(frames, where):
    if len(frames) < 2:
        raise InputError(f"{where}: a track needs at least two images, got {len(frames)}")
    for earlier, later in zip(frames, frames[1:]):
        if not later.time > earlier.time:
            raise InputError(f"{where}: times must increase, but {later.image} at {later.time:g} s "
                             f"follows {earlier.image} at {earlier.time:g} s")
    return frames


def refs_per_image(points, count, option):
    """--refs: three points for every image (then the images are aligned), or three for all (the
    images are taken as aligned already)."""
    if len(points) == 3:
        return [np.array(points)] * count
    if len(points) == 3 * count:
        return [np.array(points[3 * k:3 * k + 3]) for k in range(count)]
    raise InputError(f"{option}: expected 3 points, or 3 per image ({3 * count}), got {len(points)}")


def read_refs_file(path, count):
    """A CSV of reference points: a row x1,y1,x2,y2,x3,y3 per image, in the order of --images; a first
    row that is not numbers is a header."""
    if not os.path.isfile(path):
        raise InputError(f"--refs-file {path}: no such file")
    with open(path, newline="") as f:
        rows = [row for row in csv.reader(f) if row and any(cell.strip() for cell in row)]
    if rows:
        try:
            [float(cell) for cell in rows[0]]
        except ValueError:
            rows = rows[1:]
    if len(rows) != count:
        raise InputError(f"--refs-file {path}: {len(rows)} rows of reference points for {count} images")
    refs = []
    for number, row in enumerate(rows, 1):
        try:
            values = [float(cell) for cell in row]
        except ValueError:
            raise InputError(f"--refs-file {path}: row {number} is not six numbers") from None
        if len(values) != 6 or not all(math.isfinite(v) for v in values):
            raise InputError(f"--refs-file {path}: row {number} has {len(values)} values, expected x1,y1,x2,y2,x3,y3")
        refs.append(np.array(values).reshape(3, 2))
    return refs


def read_sequence(path):
    """(frames, pixel scale) from a sequence file."""
    if not os.path.isfile(path):
        raise InputError(f"--sequence {path}: no such file")
    try:
        with open(path) as f:
            data = json.load(f)
    except (OSError, ValueError) as error:
        raise InputError(f"--sequence {path}: not a JSON file ({error})") from None
    if not isinstance(data, dict) or not isinstance(data.get("frames"), list):
        raise InputError(f"--sequence {path}: expected an object with a 'frames' list")
    scale = check_scale(data.get("pixel_scale"), f"--sequence {path}: pixel_scale")
    base = os.path.dirname(os.path.abspath(path))
    frames = []
    for number, entry in enumerate(data["frames"]):
        where = f"--sequence {path}: frame {number}"
        try:
            image = os.path.join(base, entry["image"])
            time = float(entry["time"])
            refs = np.array(entry["refs"], float)
        except (KeyError, TypeError, ValueError):
            raise InputError(f"{where}: needs 'image', 'time' and 'refs' (three [x, y])") from None
        if refs.shape != (3, 2) or not np.all(np.isfinite(refs)) or not math.isfinite(time):
            raise InputError(f"{where}: 'refs' must be three [x, y] points and 'time' a number")
        frames.append(Frame(image, time, refs))
    return check_times(frames, f"--sequence {path}"), scale
