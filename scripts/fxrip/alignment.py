"""Image alignment by an affine transform from three reference points, and the estimate of the
alignment error from inaccurately picked reference points (thesis 5.5.2)."""
import cv2
import numpy as np

from fxrip.errors import InputError


def affine_from_points(source, target):
    """The 2x3 matrix [A | B] of x' = A x + B (5.5.1) that maps the three source points onto the
    three target points: the six coefficients solve the 6x6 linear system that (5.5.1) gives at the
    three points. Raises InputError for collinear points (no unique transform)."""
    source = np.asarray(source, float)
    target = np.asarray(target, float)
    system = np.zeros((6, 6))
    system[0::2, 0:2] = source
    system[0::2, 2] = 1.0
    system[1::2, 3:5] = source
    system[1::2, 5] = 1.0
    if abs(np.linalg.det(system)) < 1e-9 * max(1.0, np.abs(source).max()) ** 4:
        raise InputError(f"reference points {source.tolist()} are collinear: no affine transform")
    coefficients = np.linalg.solve(system, target.reshape(6))
    return coefficients.reshape(2, 3)


def apply_affine(matrix, points):
    """x' = A x + B (5.5.1) for an (n, 2) array of points."""
    points = np.asarray(points, float)
    return points @ matrix[:, :2].T + matrix[:, 2]


def warp(image, matrix, shape):
    """The image resampled into the target frame of shape (rows, columns), bilinear; pixels that
    come from outside the source repeat its border (the radiograph's background)."""
    return cv2.warpAffine(image, matrix, (shape[1], shape[0]), flags=cv2.INTER_LINEAR,
                          borderMode=cv2.BORDER_REPLICATE)


def refine_marker(image, guess, radius):
    """A dark reference marker's centre to a fraction of a pixel: the centroid of the darkness in a
    window of the given radius around the picked point, recentred three times. Darkness is the
    window's 90th percentile grey (its background) minus the grey, less half its maximum, so that
    the noise of the background does not pull the centroid towards the window's centre.

    This is an addition to the thesis, whose user zooms in to pick a point (5.5.2): it makes a
    reference point independent of where within the marker the user clicked."""
    rows, columns = image.shape
    centre = np.asarray(guess, float)
    for _ in range(3):
        x0, x1 = int(max(0, np.floor(centre[0] - radius))), int(min(columns, np.ceil(centre[0] + radius) + 1))
        y0, y1 = int(max(0, np.floor(centre[1] - radius))), int(min(rows, np.ceil(centre[1] + radius) + 1))
        if x1 - x0 < 3 or y1 - y0 < 3:
            raise InputError(f"reference point {tuple(guess)} is outside the image")
        window = image[y0:y1, x0:x1].astype(float)
        darkness = np.percentile(window, 90) - window
        darkness = np.clip(darkness - 0.5 * darkness.max(), 0.0, None)
        total = darkness.sum()
        if total <= 0:
            raise InputError(f"no dark marker within {radius} px of reference point {tuple(guess)}")
        ys, xs = np.mgrid[y0:y1, x0:x1]
        centre = np.array([(darkness * xs).sum() / total, (darkness * ys).sum() / total])
    return centre


# The error estimate of 5.5.2 (Figs. 5.10-5.13). The true reference positions are unknown, so the
# thesis studies the "mismatch alignment" instead: the affine transform from exact reference points
# to randomly perturbed ones, and the distance (5.5.3) each pixel moves under it. By the linearity
# of (5.5.1) this is equivalent to the error of the actual alignment.

def perturbations(count, radius, rng):
    """count offsets per reference point (shape (3, count, 2)), uniform in a disc of the given
    radius: the thesis picks its 40 points per reference point (Fig. 5.12) at random within five
    pixels, "without any statistical assumptions about the probability density"."""
    r = radius * np.sqrt(rng.random((3, count)))
    angle = 2.0 * np.pi * rng.random((3, count))
    return np.stack([r * np.cos(angle), r * np.sin(angle)], axis=-1)


def mismatch_error(refs, perturbed, points):
    """The alignment error (5.5.3) at each point under the mismatch alignment from the exact
    reference points to the perturbed ones: steps (ii) and (iii) of the thesis's study."""
    matrix = affine_from_points(refs, perturbed)
    return np.linalg.norm(apply_affine(matrix, points) - points, axis=1)


def barycentric(refs, points):
    """The barycentric coordinates (n, 3) of points in the triangle of the reference points. An
    affine map moves a point by the same combination of the moves of the three reference points,
    which is what makes the combination study below cheap: for perturbations d1, d2, d3 the mismatch
    alignment moves x by l1(x) d1 + l2(x) d2 + l3(x) d3 (checked against mismatch_error in the tests)."""
    refs = np.asarray(refs, float)
    edges = np.stack([refs[1] - refs[0], refs[2] - refs[0]], axis=1)
    l12 = np.linalg.solve(edges, (np.asarray(points, float) - refs[0]).T).T
    return np.column_stack([1.0 - l12.sum(axis=1), l12])


def single_point_study(refs, offsets, points):
    """Fig. 5.13A: the mean error at each point when only reference point i is perturbed (shape
    (n, 3)), zero on the line through the other two and growing linearly away from it, and their
    sum, the superposition the thesis gives as an upper bound of the mean error (shape (n,))."""
    weights = barycentric(refs, points)
    mean_offset = np.linalg.norm(offsets, axis=2).mean(axis=1)
    single = np.abs(weights) * mean_offset
    return single, single.sum(axis=1)


def combination_study(refs, offsets, points):
    """Fig. 5.13B: the mean, standard deviation and maximum of the error at each point over every
    combination of the three reference points' perturbations (count^3 of them, 64,000 for 40 each,
    as in the thesis)."""
    points = np.asarray(points, float)
    results = [_combinations(refs, offsets, points[start:start + 256]) for start in range(0, len(points), 256)]
    return tuple(np.concatenate(parts) for parts in zip(*results))


def _combinations(refs, offsets, points):
    """combination_study for a chunk of points (the chunks bound the memory: points x count^2)."""
    weights = barycentric(refs, points)
    count = offsets.shape[1]
    moves = weights[:, :, None, None] * offsets[None, :, :, :]  # (n, 3, count, 2)
    partial = moves[:, 1, :, None, :] + moves[:, 2, None, :, :]  # (n, count, count, 2): points 2 and 3
    total = np.zeros(len(points))
    total_sq = np.zeros(len(points))
    largest = np.zeros(len(points))
    for first in range(count):
        error = np.linalg.norm(partial + moves[:, 0, first, None, None, :], axis=-1)
        total += error.sum(axis=(1, 2))
        total_sq += (error ** 2).sum(axis=(1, 2))
        largest = np.maximum(largest, error.max(axis=(1, 2)))
    combinations = count ** 3
    mean = total / combinations
    std = np.sqrt(np.maximum(total_sq / combinations - mean ** 2, 0.0))
    return mean, std, largest


def inside_triangle(refs, points):
    """Whether each point lies in the triangle of the reference points, where the thesis finds the
    error small and wants the fragment to be."""
    return np.all(barycentric(refs, points) >= 0.0, axis=1)
