"""A fragment's outline: the closed edge contour at a picked point, its centre of area, the
star-convex simplification and the area-weighted discretisation (thesis 5.5.3, Figs. 5.15, 5.16)."""
import cv2
import numpy as np

from fxrip.errors import InputError


def _contours(edge_image, min_area):
    """The closed contours of an edge image with at least min_area square pixels, as float arrays."""
    contours, _ = cv2.findContours(edge_image, cv2.RETR_LIST, cv2.CHAIN_APPROX_NONE)
    return [c for c in contours if len(c) >= 3 and abs(cv2.contourArea(c)) >= min_area]


def outline_at(edge_image, point, min_area, what):
    """The smallest closed contour that contains the point, else the nearest one (then within 10 px).

    A Canny outline is a band of edge pixels with a contour on each side: a point inside the
    fragment picks the inner one, a point on the outline (the thesis's user "selects one point on the
    outline", 5.5) the outer one. what names the point for the message."""
    contours = _contours(edge_image, min_area)
    if not contours:
        raise InputError(f"{what}: no closed outline of at least {min_area:g} px^2 in the edge image "
                         "(lower --c2 or --min-area)")
    point = (float(point[0]), float(point[1]))
    distances = np.array([cv2.pointPolygonTest(c, point, True) for c in contours])
    inside = np.flatnonzero(distances >= 0)
    if inside.size:
        best = min(inside, key=lambda i: abs(cv2.contourArea(contours[i])))
    else:
        best = int(np.argmax(distances))
        if distances[best] < -10.0:
            raise InputError(f"{what}: no closed outline contains {point} or is within 10 px of it "
                             f"(the nearest is {-distances[best]:.0f} px away)")
    return contours[best].reshape(-1, 2).astype(float)


def outline_like(edge_image, predicted, area, min_area, what):
    """The outline of the fragment in a later frame: of the contours whose area is within a factor
    of two of the last outline's, the one whose centre is nearest the predicted centre, refined to
    the smallest contour containing its centre (the same side of the edge band as outline_at)."""
    candidates = [c.reshape(-1, 2).astype(float) for c in _contours(edge_image, min_area)
                  if 0.5 * area <= abs(cv2.contourArea(c)) <= 2.0 * area]
    if not candidates:
        raise InputError(f"{what}: no closed outline with an area near {area:.0f} px^2 "
                         "(give --pick for every image)")
    centres = np.array([area_centroid(c) for c in candidates])
    nearest = int(np.argmin(np.linalg.norm(centres - predicted, axis=1)))
    return outline_at(edge_image, centres[nearest], min_area, what)


def signed_area(polygon):
    """The polygon's area, positive for counter-clockwise vertices (shoelace formula)."""
    x, y = polygon[:, 0], polygon[:, 1]
    return 0.5 * float(np.dot(x, np.roll(y, -1)) - np.dot(np.roll(x, -1), y))


def _triangles(polygon, apex):
    """Signed areas and centres of the triangles (apex, p_i, p_i+1)."""
    p, q = polygon - apex, np.roll(polygon, -1, axis=0) - apex
    areas = 0.5 * (p[:, 0] * q[:, 1] - p[:, 1] * q[:, 0])
    centres = apex + (p + q) / 3.0
    return areas, centres


def area_centroid(polygon):
    """The centre of area x0 (5.5.8): the area-weighted mean of the centres of the triangles from the
    mean of the vertices to each edge (Fig. 5.15A-B). Signed areas make it exact for any polygon."""
    areas, centres = _triangles(polygon, polygon.mean(axis=0))
    return (centres * areas[:, None]).sum(axis=0) / areas.sum()


def counter_clockwise(polygon):
    """The polygon with its vertices in counter-clockwise order (positive triangle orientation)."""
    return polygon if signed_area(polygon) > 0 else polygon[::-1].copy()


def star_convex(polygon, centre):
    """The star-convex simplification about x0 (5.5.7, Fig. 5.15C): nodes whose triangle with x0
    and the node before it is negatively oriented (the outline turns back, seen from x0) are
    removed, repeatedly, until every triangle is positive. Every ray from x0 then meets the outline
    once, which the area-weighted discretisation needs."""
    star = counter_clockwise(polygon)
    while True:
        areas, _ = _triangles(star, centre)
        backwards = np.flatnonzero(areas < 0.0)
        if backwards.size == 0:
            return star
        # the node at the end of each backward edge; one of two neighbouring ones per pass, so that
        # a pass never removes both ends of a fold and the next pass sees the new edge.
        ends = (backwards + 1) % len(star)
        ends = ends[np.concatenate([[True], np.diff(ends) > 1])]
        if len(star) - ends.size < 3:
            raise InputError("the outline folds around its centre of area: no star-convex simplification")
        star = np.delete(star, ends, axis=0)


def discretise(star, centre, count, offset=0.0):
    """count points on a star-convex outline such that the triangles from x0 to consecutive points
    have equal areas (Fig. 5.16). Along an edge the triangle area grows linearly, so each point is
    placed exactly. offset (in units of one triangle's area) moves the start point from the first
    vertex along the outline."""
    areas, _ = _triangles(star, centre)
    cumulative = np.concatenate([[0.0], np.cumsum(areas)])
    targets = (np.arange(count) + offset) * (cumulative[-1] / count)
    edge = np.clip(np.searchsorted(cumulative, targets, side="right") - 1, 0, len(star) - 1)
    t = np.divide(targets - cumulative[edge], areas[edge], out=np.zeros(count), where=areas[edge] > 0)
    start, end = star[edge], np.roll(star, -1, axis=0)[edge]
    return start + t[:, None] * (end - start)
