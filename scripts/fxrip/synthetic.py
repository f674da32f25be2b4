"""Radiograph-like images of a fragment of known outline and motion, for validating FXRIP.

Each frame is what one anode of a multi-anode flash X-ray (thesis 5.2.2) would record: a dark
fragment and three dark reference markers on a light, unevenly lit background, the grey value
falling exponentially with the thickness crossed (I = I0 exp(-mu t)), with photon (Poisson) and read
(Gaussian) noise. The fragment moves at a constant velocity and turns at a constant rate; every
frame but the first sees the whole scene through its own small affine distortion (each anode looks
from another position: the parallax that 5.5.2 aligns away). The first frame is undistorted: it is
the reference frame in which the pixel scale holds.

Writes frame_NN.png (16-bit by default) and sequence.json, the metadata FXRIP reads (times, pixel
scale, the reference markers' positions in each image) plus a "truth" section FXRIP ignores.

    /usr/bin/python3 scripts/fxrip/synthetic.py --out DIR [--shape polygon|cylinder] [--seed N] ...
"""
import argparse
import json
import os
import sys

import cv2
import numpy as np

if __package__ in (None, ""):  # run as a script: make the package importable
    sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
from fxrip.images import write_png  # noqa: E402

SUPERSAMPLING = 4  # the outlines are drawn at 4x and averaged down, for sub-pixel edges


def irregular_polygon(rng, radius, vertices=9):
    """A star-shaped irregular polygon about the origin (y up): jittered angles, radii 0.55..1."""
    angles = 2.0 * np.pi * (np.arange(vertices) + rng.uniform(-0.3, 0.3, vertices)) / vertices
    radii = radius * rng.uniform(0.55, 1.0, vertices)
    return np.column_stack([radii * np.cos(angles), radii * np.sin(angles)])


def cylinder_silhouette(length, diameter, nose_points=24):
    """The side view of a cylinder with a hemispherical nose (the thesis's surrogate, 5.3), along x,
    its centre of area at the origin."""
    r = 0.5 * diameter
    body = length - r
    nose = np.linspace(-0.5 * np.pi, 0.5 * np.pi, nose_points)
    outline = np.vstack([[[0.0, -r]], np.column_stack([body + r * np.cos(nose), r * np.sin(nose)]), [[0.0, r]]])
    area_body, area_nose = body * diameter, 0.5 * np.pi * r * r
    centre_x = (area_body * 0.5 * body + area_nose * (body + 4.0 * r / (3.0 * np.pi))) / (area_body + area_nose)
    return outline - [centre_x, 0.0]


def circle(radius, points=48):
    angles = np.linspace(0.0, 2.0 * np.pi, points, endpoint=False)
    return radius * np.column_stack([np.cos(angles), np.sin(angles)])


def random_distortion(rng, amplitude):
    """A small affine map [A | B] of the whole image: rotation, scale and shear of the order of
    amplitude (relative) and a shift of 1000 amplitude pixels."""
    angle = rng.uniform(-1.0, 1.0) * amplitude
    scale = 1.0 + rng.uniform(-1.0, 1.0, 2) * amplitude
    shear = rng.uniform(-1.0, 1.0) * amplitude
    rotation = np.array([[np.cos(angle), -np.sin(angle)], [np.sin(angle), np.cos(angle)]])
    linear = rotation @ np.array([[scale[0], shear], [0.0, scale[1]]])
    return np.column_stack([linear, rng.uniform(-1.0, 1.0, 2) * 1000.0 * amplitude])


def place(outline_up, centre_px, angle_deg, distortion):
    """A y-up outline turned counter-clockwise (as seen on the image) by angle, put at a pixel
    centre of the reference frame, and mapped into the frame's image by its distortion."""
    a = np.radians(angle_deg)
    turned = outline_up @ np.array([[np.cos(a), np.sin(a)], [-np.sin(a), np.cos(a)]])
    pixels = centre_px + turned * [1.0, -1.0]
    return pixels @ distortion[:, :2].T + distortion[:, 2]


def render(shape, polygons, rim, attenuation, photons, read_noise, rng):
    """The radiograph of the polygons (pixel coordinates): thickness rising over rim pixels from each
    outline to a plateau (a rounded edge, as a body's chord does), transmission exp(-attenuation t),
    a background lit 15 % less at the corners than at the centre, then noise."""
    rows, columns = shape
    mask = np.zeros((rows * SUPERSAMPLING, columns * SUPERSAMPLING), np.uint8)
    fixed = 16  # cv2.fillPoly's fractional bits: vertices to 1/16 of a supersampled pixel
    for polygon in polygons:
        points = np.round((polygon + 0.5) * SUPERSAMPLING * fixed - 0.5 * fixed).astype(np.int32)
        cv2.fillPoly(mask, [points], 1, lineType=cv2.LINE_8, shift=4)
    depth = cv2.distanceTransform(mask, cv2.DIST_L2, 5) / SUPERSAMPLING
    thickness = np.sqrt(np.clip(depth / rim, 0.0, 1.0))
    thickness = cv2.resize(thickness, (columns, rows), interpolation=cv2.INTER_AREA)
    y, x = np.mgrid[0:rows, 0:columns]
    r2 = ((x - 0.5 * columns) ** 2 + (y - 0.5 * rows) ** 2) / (0.25 * (columns ** 2 + rows ** 2))
    intensity = 0.85 * (1.0 - 0.15 * r2) * np.exp(-attenuation * thickness)
    if photons > 0:
        intensity = rng.poisson(intensity * photons) / photons
    return intensity + rng.normal(0.0, read_noise, intensity.shape)


def generate(out, shape="polygon", seed=1, size=(480, 720), times_us=(0, 30, 62, 95, 125, 160),
             scale=2.5e-4, velocity=(450.0, 120.0), angular_velocity=5000.0, start=(260.0, 280.0),
             start_angle=10.0, distortion=0.01, photons=300.0, read_noise=0.02, bits=16):
    """Writes the frames and sequence.json into out; returns the metadata written."""
    rng = np.random.default_rng(seed)
    outline = irregular_polygon(rng, 55.0) if shape == "polygon" else cylinder_silhouette(110.0, 36.0)
    outline -= _area_centre(outline)
    markers = np.array([[30.0, 30.0], [700.0, 40.0], [380.0, 450.0]])
    velocity_px = np.array([velocity[0], -velocity[1]]) / scale
    os.makedirs(out, exist_ok=True)
    frames, truth_frames = [], []
    for k, t_us in enumerate(times_us):
        t = 1e-6 * t_us
        warp = np.array([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0]]) if k == 0 else random_distortion(rng, distortion)
        centre = np.asarray(start) + velocity_px * t
        angle = start_angle + np.degrees(angular_velocity * t)
        fragment = place(outline, centre, angle, warp)
        discs = [place(circle(6.0), m, 0.0, warp) for m in markers]
        image = render(size, [fragment] + discs, 4.0, 1.4, photons, read_noise, rng)
        name = f"frame_{k:02d}.png"
        write_png(os.path.join(out, name), np.clip(image, 0.0, 1.0), bits)
        refs = markers @ warp[:, :2].T + warp[:, 2]
        frames.append({"image": name, "time": t, "refs": refs.round(3).tolist()})
        truth_frames.append({"centre_px": centre.tolist(), "angle_deg": angle, "distortion": warp.tolist()})
    metadata = {
        "pixel_scale": scale,
        "frames": frames,
        "truth": {"shape": shape, "seed": seed, "velocity_m_s": list(velocity), "angular_velocity_rad_s": angular_velocity,
                  "outline_up_px": outline.round(4).tolist(), "frames": truth_frames},
    }
    with open(os.path.join(out, "sequence.json"), "w") as f:
        json.dump(metadata, f, indent=1)
    return metadata


def _area_centre(polygon):
    x, y = polygon[:, 0], polygon[:, 1]
    cross = x * np.roll(y, -1) - np.roll(x, -1) * y
    return np.array([((x + np.roll(x, -1)) * cross).sum(), ((y + np.roll(y, -1)) * cross).sum()]) / (3.0 * cross.sum())


def main(argv=None):
    parser = argparse.ArgumentParser(description="Writes synthetic FXR frames of known fragment motion.")
    parser.add_argument("--out", required=True, help="directory for frame_NN.png and sequence.json")
    parser.add_argument("--shape", choices=["polygon", "cylinder"], default="polygon")
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--distortion", type=float, default=0.01,
                        help="relative size of each frame's affine distortion (0: none)")
    parser.add_argument("--photons", type=float, default=300.0, help="photons per background pixel (0: no Poisson noise)")
    parser.add_argument("--read-noise", type=float, default=0.02, help="Gaussian noise, fraction of full scale")
    parser.add_argument("--angular-velocity", type=float, default=5000.0, help="rad/s, counter-clockwise on the image")
    parser.add_argument("--bits", type=int, choices=[8, 16], default=16)
    args = parser.parse_args(argv)
    generate(args.out, shape=args.shape, seed=args.seed, distortion=args.distortion, photons=args.photons,
             read_noise=args.read_noise, angular_velocity=args.angular_velocity, bits=args.bits)


if __name__ == "__main__":
    main()
