"""The rotation angle between two outlines of a fragment (thesis 5.5.3): the point matching
algorithm (PMA) with the Kabsch algorithm, and the nearest-neighbour algorithm (NNA) minimised by a
uniform bracket minimum search (BMS), Newton-Raphson (NR) or Newton-Raphson with a starting guess
(NR+). Angles are in degrees, counter-clockwise positive, and are the rotation from outline A (the
earlier image) to outline B: B = R(phi) A about the centres of area."""
from dataclasses import dataclass

import numpy as np

from fxrip.outline import discretise


@dataclass
class Match:
    angle: float           # degrees, A -> B
    error: float           # the matching error eps_m (5.5.4) at that angle, in pixels
    evaluations: int       # how many times eps_m (or a Kabsch fit, for the PMA) was evaluated


def _rotate(points, degrees):
    c, s = np.cos(np.radians(degrees)), np.sin(np.radians(degrees))
    return points @ np.array([[c, s], [-s, c]])


def kabsch_angle(a, b):
    """The Kabsch algorithm in two dimensions (thesis ref. [108]) for point sets relative to their
    centres: the angle phi that minimises sum |R(phi) a_j - b_j|^2 is atan2(sum a x b, sum a . b).
    For several candidate pairings at once, a and b may carry a leading axis."""
    cross = (a[..., 0] * b[..., 1] - a[..., 1] * b[..., 0]).sum(axis=-1)
    dot = (a * b).sum(axis=-1).sum(axis=-1)
    return np.degrees(np.arctan2(cross, dot))


def point_matching(star_a, centre_a, star_b, centre_b, count, oversample):
    """PMA (5.5.3, Figs. 5.15-5.18): both outlines discretised with count area-weighted points
    (step 2); for every possible start point on B the Kabsch angle of the pairing and its matching
    error (5.5.4), and the pairing with the smallest error (step 3).

    The thesis tries the count start points of B's discretisation, so A's and B's first points may
    be up to half a triangle apart, an angle error of up to 180/count degrees. Trying oversample
    start points per triangle (B discretised count*oversample times, every oversample-th point one
    pairing) keeps the algorithm and shrinks that part of the error by the factor oversample."""
    a = discretise(star_a, centre_a, count) - centre_a
    fine = discretise(star_b, centre_b, count * oversample) - centre_b
    starts = np.arange(count * oversample)
    pairings = fine[(starts[:, None] + oversample * np.arange(count)[None, :]) % len(fine)]
    angles = kabsch_angle(a[None, :, :], pairings)
    c, s = np.cos(np.radians(angles)), np.sin(np.radians(angles))
    rotated = np.stack([c[:, None] * a[:, 0] - s[:, None] * a[:, 1], s[:, None] * a[:, 0] + c[:, None] * a[:, 1]], axis=-1)
    errors = np.linalg.norm(rotated - pairings, axis=-1).mean(axis=1)
    best = int(np.argmin(errors))
    return Match(float(angles[best]), float(errors[best]), len(starts))


def distances_to_polygon(points, polygon):
    """The distance of each point to a closed polygon: the smallest over its edges of the foot-point
    distance (5.5.9, Fig. 5.20). With c the foot point's position along an edge, the distance is |d|
    for 0 <= c <= 1 and the nearer end point's distance otherwise, which is the distance to the
    foot point with c clipped to [0, 1].

    The thesis compares a point with three edges either side of the previous point's nearest edge
    only, to save time in a loop over the points; numpy evaluates all point-edge pairs faster than
    such a loop, and exactly."""
    start = polygon[None, :, :]
    edge = np.roll(polygon, -1, axis=0)[None, :, :] - start
    relative = points[:, None, :] - start
    length_sq = np.maximum((edge ** 2).sum(axis=-1), 1e-300)
    c = np.clip((relative * edge).sum(axis=-1) / length_sq, 0.0, 1.0)
    return np.linalg.norm(relative - c[..., None] * edge, axis=-1).min(axis=1)


class NearestNeighbourError:
    """The NNA's matching error eps_m(phi) (5.5.4, Fig. 5.19): B discretised with count area-weighted
    points, turned back by phi about its centre and placed on A's centre; the mean distance of those
    points to A's star-convex outline. It is smallest where the two areas overlap best."""

    def __init__(self, star_a, centre_a, star_b, centre_b, count):
        self.polygon = star_a - centre_a
        self.points = discretise(star_b, centre_b, count) - centre_b
        self.evaluations = 0

    def __call__(self, degrees):
        self.evaluations += 1
        return float(distances_to_polygon(_rotate(self.points, -degrees), self.polygon).mean())


def bracket_minimum(error, begin=-180.0, end=180.0, step=0.4):
    """Uniform BMS (5.5.3 (a)): eps_m at phi_i = phi_beg + i dphi and the smallest; accurate to
    dphi / 2 (0.4 degrees in the thesis, so that it does not matter in the error budget)."""
    angles = np.linspace(begin, end, int(round((end - begin) / step)) + 1)
    values = np.array([error(a) for a in angles])
    best = int(np.argmin(values))
    return float(angles[best]), float(values[best])


# The thesis sets the difference step of (5.5.11) to 0.05 without a unit. We read radians (2.865
# degrees): on five synthetic sequences (25 pairs) NR then misses the true angle by 0.21 degrees on
# average (0.53 at most), against 0.26 (0.66) for 0.05 degrees, whose differences see the kinks of
# the piecewise-linear eps_m; without the step halving below, 0.05 degrees stalls or runs off
# (1-2 degrees on average, single pairs 6-9 degrees off).
NR_DELTA = float(np.degrees(0.05))


def newton_raphson(error, start=0.0, delta=NR_DELTA, relaxation=0.5, iterations=20, tolerance=1e-3,
                   largest_step=10.0):
    """NR (5.5.3 (b)): the zero of eps_m' by x_n+1 = x_n - c f(x_n) / f'(x_n) (5.5.10) with f = eps_m'
    and f' = eps_m'' by central differences of step delta degrees (5.5.11), relaxation c = 0.5, and
    c := -1/c where eps_m'' < 0 so that the step goes downhill instead of towards a maximum.

    Safeguards the thesis does not state: the sign rule fixes the direction, but where eps_m'' is
    nearly zero (eps_m is piecewise linear in phi, flat in curvature along its arms) the length is
    arbitrary, so a step is at most largest_step degrees and is halved (up to eight times) while it
    would raise eps_m. The iteration stops after a step below tolerance degrees. Returns the angle
    and its eps_m."""
    x = float(start)
    for _ in range(iterations):
        minus, centre, plus = error(x - delta), error(x), error(x + delta)
        slope = (plus - minus) / (2.0 * delta)
        curvature = (plus - 2.0 * centre + minus) / delta ** 2
        c = relaxation if curvature > 0 else -1.0 / relaxation
        step = -c * slope / curvature if curvature != 0 else -np.sign(slope) * largest_step
        step = float(np.clip(step, -largest_step, largest_step))
        for _ in range(8):
            if error(x + step) <= centre:
                break
            step *= 0.5
        x += step
        if abs(step) < tolerance:
            break
    return x, error(x)


def nearest_neighbour(error, method, previous=None, start_guess="bracket", bms_step=0.4, coarse_step=10.0,
                      nr_options=None):
    """The NNA's minimum by method "bms", "nr" (from 0 degrees) or "nrplus" (5.5.3 (c): from the last
    pair's angle when start_guess is "previous" and there is one, else from a BMS with a coarse
    step)."""
    nr_options = nr_options or {}
    if method == "bms":
        angle, value = bracket_minimum(error, step=bms_step)
    elif method == "nr":
        angle, value = newton_raphson(error, start=0.0, **nr_options)
    elif method == "nrplus":
        if start_guess == "previous" and previous is not None:
            start = previous
        else:
            start, _ = bracket_minimum(error, step=coarse_step)
        angle, value = newton_raphson(error, start=start, **nr_options)
    else:
        raise ValueError(f"unknown nearest-neighbour method {method!r}")
    return Match((angle + 180.0) % 360.0 - 180.0, value, error.evaluations)
