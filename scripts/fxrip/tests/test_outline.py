"""Centre of area (5.5.8), star-convex simplification (5.5.7) and area-weighted discretisation."""
import unittest

import numpy as np

from fxrip import outline
from fxrip.matching import distances_to_polygon

# An L of a 4 x 1 bar and a 1 x 3 upright: centre of area ((4 * (2, 0.5) + 3 * (0.5, 2.5)) / 7).
L_SHAPE = np.array([[0, 0], [4, 0], [4, 1], [1, 1], [1, 4], [0, 4]], float)


def triangle_areas(polygon, centre):
    p, q = polygon - centre, np.roll(polygon, -1, axis=0) - centre
    return 0.5 * (p[:, 0] * q[:, 1] - p[:, 1] * q[:, 0])


class CentreOfArea(unittest.TestCase):
    def test_l_shape(self):
        np.testing.assert_allclose(outline.area_centroid(L_SHAPE), [9.5 / 7, 9.5 / 7], atol=1e-12)

    def test_orientation_and_start_do_not_matter(self):
        reordered = np.roll(L_SHAPE[::-1], 2, axis=0)
        np.testing.assert_allclose(outline.area_centroid(reordered), [9.5 / 7, 9.5 / 7], atol=1e-12)


class StarConvex(unittest.TestCase):
    def test_convex_outline_is_kept(self):
        square = np.array([[0, 0], [2, 0], [2, 2], [0, 2]], float)
        np.testing.assert_array_equal(outline.star_convex(square, np.array([1.0, 1.0])), square)

    def test_fold_is_removed(self):
        # a square whose top edge has a hook turning back past the centre's ray: (2,2) -> (1.5,3)
        # -> (1.8,2.5) runs clockwise seen from the centre (1,1)
        hooked = np.array([[0, 0], [2, 0], [2, 2], [1.5, 3.0], [1.8, 2.5], [1.0, 3.2], [0, 2]], float)
        centre = np.array([1.0, 1.0])
        star = outline.star_convex(hooked, centre)
        self.assertTrue(np.all(triangle_areas(star, centre) > 0))
        self.assertEqual(len(star), len(hooked) - 1)
        self.assertFalse(any(np.allclose(p, [1.8, 2.5]) for p in star))

    def test_clockwise_input_comes_out_counter_clockwise(self):
        centre = outline.area_centroid(L_SHAPE)
        star = outline.star_convex(L_SHAPE[::-1], centre)
        self.assertGreater(outline.signed_area(star), 0)


class Discretisation(unittest.TestCase):
    def setUp(self):
        angles = np.linspace(0, 2 * np.pi, 37, endpoint=False)
        radii = 10 + 3 * np.sin(3 * angles) + np.cos(5 * angles)
        self.polygon = np.column_stack([radii * np.cos(angles), radii * np.sin(angles)])
        self.centre = outline.area_centroid(self.polygon)

    def swept_area(self, point):
        """The area swept by the ray from the centre along the outline from its first vertex to point."""
        starts, ends = self.polygon, np.roll(self.polygon, -1, axis=0)
        on_edge = [distances_to_polygon(point[None, :], np.array([a, b]))[0] for a, b in zip(starts, ends)]
        edge = int(np.argmin(on_edge))
        t = np.linalg.norm(point - starts[edge]) / np.linalg.norm(ends[edge] - starts[edge])
        areas = triangle_areas(self.polygon, self.centre)
        return areas[:edge].sum() + t * areas[edge]

    def test_points_on_the_outline_sweep_equal_areas(self):
        count = 25
        points = outline.discretise(self.polygon, self.centre, count, offset=0.3)
        self.assertLess(distances_to_polygon(points, self.polygon).max(), 1e-9)
        swept = np.array([self.swept_area(p) for p in points])
        share = outline.signed_area(self.polygon) / count
        np.testing.assert_allclose(swept, (np.arange(count) + 0.3) * share, rtol=0, atol=1e-9 * share * count)


if __name__ == "__main__":
    unittest.main()
