"""Kabsch, the foot-point distance (5.5.9), the PMA and the nearest-neighbour minimisers on outlines
turned by a known angle."""
import unittest

import numpy as np

from fxrip import matching, outline


def turned(points, degrees):
    a = np.radians(degrees)
    return points @ np.array([[np.cos(a), np.sin(a)], [-np.sin(a), np.cos(a)]])


def irregular(vertices=23, seed=3):
    rng = np.random.default_rng(seed)
    angles = np.sort(rng.uniform(0, 2 * np.pi, vertices))
    radii = 40 * rng.uniform(0.6, 1.0, vertices)
    return np.column_stack([radii * np.cos(angles), radii * np.sin(angles)])


class Kabsch(unittest.TestCase):
    def test_recovers_rotation(self):
        a = np.random.default_rng(0).normal(size=(30, 2))
        self.assertAlmostEqual(float(matching.kabsch_angle(a, turned(a, 23.4))), 23.4, places=9)
        self.assertAlmostEqual(float(matching.kabsch_angle(a, turned(a, -170.0))), -170.0, places=9)


class FootPointDistance(unittest.TestCase):
    def test_against_densely_sampled_edges(self):
        polygon = irregular()
        points = np.random.default_rng(1).uniform(-60, 60, (50, 2))
        t = np.linspace(0, 1, 4001)[:, None, None]
        dense = (polygon[None] + t * (np.roll(polygon, -1, axis=0)[None] - polygon[None])).reshape(-1, 2)
        brute = np.linalg.norm(points[:, None, :] - dense[None, :, :], axis=-1).min(axis=1)
        exact = matching.distances_to_polygon(points, polygon)
        self.assertTrue(np.all(exact <= brute + 1e-12))
        np.testing.assert_allclose(exact, brute, atol=0.02)


class Rotation(unittest.TestCase):
    """B is A turned by a known angle about its centre, shifted, its vertices starting elsewhere: every
    method must find the angle."""

    def shapes(self, degrees):
        a = irregular()
        b = np.roll(turned(a, degrees), 7, axis=0) + [300.0, -120.0]
        pairs = []
        for p in (a, b):
            centre = outline.area_centroid(p)
            pairs.append((outline.star_convex(p, centre), centre))
        return pairs

    def test_point_matching(self):
        for degrees in (17.0, -33.0, 120.0):
            (sa, ca), (sb, cb) = self.shapes(degrees)
            match = matching.point_matching(sa, ca, sb, cb, 60, 8)
            self.assertAlmostEqual(match.angle, degrees, delta=0.3)

    def test_oversampling_beats_the_thesis_start_points(self):
        (sa, ca), (sb, cb) = self.shapes(17.0)
        coarse = [abs(matching.point_matching(sa, ca, sb, cb, n, 1).angle - 17.0) for n in (20, 30)]
        fine = [abs(matching.point_matching(sa, ca, sb, cb, n, 8).angle - 17.0) for n in (20, 30)]
        self.assertLess(max(fine), max(coarse))

    def test_nearest_neighbour_methods(self):
        for degrees in (17.0, -12.0):
            (sa, ca), (sb, cb) = self.shapes(degrees)
            # BMS to dphi / 2 (its eps_m there is about 0.2 degrees times the mean radius of 32 px)
            for method, tolerance, residual in (("bms", 0.2 + 1e-9, 0.12), ("nr", 0.05, 0.03), ("nrplus", 0.05, 0.03)):
                error = matching.NearestNeighbourError(sa, ca, sb, cb, 60)
                match = matching.nearest_neighbour(error, method)
                self.assertAlmostEqual(match.angle, degrees, delta=tolerance, msg=method)
                self.assertLess(match.error, residual, msg=method)

    def test_nrplus_finds_rotations_beyond_the_basin_of_nr_from_zero(self):
        # NR is only locally convergent (5.5.3 (b)): for -33 degrees this shape's eps_m has a local
        # minimum near 2 degrees, which NR from 0 finds; NR+'s coarse bracket start does not
        (sa, ca), (sb, cb) = self.shapes(-33.0)
        nr = matching.nearest_neighbour(matching.NearestNeighbourError(sa, ca, sb, cb, 60), "nr")
        self.assertGreater(abs(nr.angle + 33.0), 20.0)
        for degrees in (-33.0, 150.0):
            (sa, ca), (sb, cb) = self.shapes(degrees)
            match = matching.nearest_neighbour(matching.NearestNeighbourError(sa, ca, sb, cb, 60), "nrplus")
            self.assertAlmostEqual(match.angle, degrees, delta=0.05)

    def test_nrplus_starts_from_the_previous_angle(self):
        (sa, ca), (sb, cb) = self.shapes(-33.0)
        error = matching.NearestNeighbourError(sa, ca, sb, cb, 60)
        match = matching.nearest_neighbour(error, "nrplus", previous=-30.0, start_guess="previous")
        self.assertAlmostEqual(match.angle, -33.0, delta=0.05)
        self.assertLess(match.evaluations, 150)  # no bracket search (37 evaluations at 10 degrees)


class NewtonRaphson(unittest.TestCase):
    def test_parabola_converges_with_relaxation(self):
        x, value = matching.newton_raphson(lambda p: (p - 3.0) ** 2 + 1.0, start=0.0)
        self.assertAlmostEqual(x, 3.0, places=2)
        self.assertAlmostEqual(value, 1.0, places=4)

    def test_goes_downhill_from_a_maximum_side(self):
        # eps = cos: at 0.5 rad (28.6 deg) the curvature is negative; c := -1/c must lead downhill to 180
        x, _ = matching.newton_raphson(lambda p: np.cos(np.radians(p)), start=28.6, iterations=200)
        self.assertAlmostEqual(x, 180.0, delta=0.1)


if __name__ == "__main__":
    unittest.main()
