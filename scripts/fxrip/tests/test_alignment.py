"""The affine transform from three points (5.5.1), marker refinement, and the alignment error study
(5.5.2, Fig. 5.13) against the transform applied point by point."""
import unittest

import cv2
import numpy as np

from fxrip import alignment
from fxrip.errors import InputError

REFS = np.array([[40.0, 30.0], [600.0, 60.0], [300.0, 420.0]])


class AffineFromPoints(unittest.TestCase):
    def test_recovers_a_known_transform(self):
        truth = np.array([[1.01, 0.02, -7.5], [-0.015, 0.99, 4.25]])
        target = alignment.apply_affine(truth, REFS)
        np.testing.assert_allclose(alignment.affine_from_points(REFS, target), truth, atol=1e-12)

    def test_matches_opencv(self):
        target = REFS + [[3.0, -2.0], [1.0, 4.0], [-5.0, 0.5]]
        expected = cv2.getAffineTransform(REFS.astype(np.float32), target.astype(np.float32))
        np.testing.assert_allclose(alignment.affine_from_points(REFS, target), expected, atol=1e-4)

    def test_collinear_points_are_refused(self):
        with self.assertRaisesRegex(InputError, "collinear"):
            alignment.affine_from_points([[0, 0], [10, 10], [20, 20]], REFS)


class RefineMarker(unittest.TestCase):
    def test_finds_a_noisy_disc_centre(self):
        rng = np.random.default_rng(4)
        ys, xs = np.mgrid[0:80, 0:80]
        centre = np.array([41.3, 37.8])
        inside = (xs - centre[0]) ** 2 + (ys - centre[1]) ** 2 <= 36.0
        image = np.where(inside, 0.3, 0.85) + rng.normal(0, 0.03, xs.shape)
        found = alignment.refine_marker(image, centre + [3.0, -2.5], 10.0)
        self.assertLess(np.linalg.norm(found - centre), 0.15)


class ErrorStudy(unittest.TestCase):
    def setUp(self):
        self.offsets = alignment.perturbations(12, 5.0, np.random.default_rng(2))
        xs, ys = np.meshgrid(np.linspace(0, 700, 8), np.linspace(0, 480, 6))
        self.points = np.column_stack([xs.ravel(), ys.ravel()])

    def test_perturbations_lie_in_the_disc(self):
        radii = np.linalg.norm(self.offsets, axis=2)
        self.assertLessEqual(radii.max(), 5.0)
        self.assertEqual(self.offsets.shape, (3, 12, 2))

    def test_combinations_equal_the_transform_applied_to_every_pixel(self):
        # steps (i)-(iv) of 5.5.2 literally: every combination's affine map, applied to the points
        errors = np.array([alignment.mismatch_error(REFS, REFS + [self.offsets[0, a], self.offsets[1, b], self.offsets[2, c]],
                                                    self.points)
                           for a in range(12) for b in range(12) for c in range(12)])
        mean, std, largest = alignment.combination_study(REFS, self.offsets, self.points)
        np.testing.assert_allclose(mean, errors.mean(axis=0), rtol=1e-9)
        np.testing.assert_allclose(std, errors.std(axis=0), rtol=1e-6, atol=1e-9)
        np.testing.assert_allclose(largest, errors.max(axis=0), rtol=1e-9)

    def test_single_point_error_vanishes_on_the_line_of_the_other_two(self):
        on_line = REFS[1] + np.linspace(-0.5, 1.5, 5)[:, None] * (REFS[2] - REFS[1])
        single, _ = alignment.single_point_study(REFS, self.offsets, on_line)
        np.testing.assert_allclose(single[:, 0], 0.0, atol=1e-9)
        # and grows linearly away from it: twice as far from the line, twice the error
        normal_steps = REFS[1] + np.outer([0.25, 0.5], REFS[0] - REFS[1])
        single, _ = alignment.single_point_study(REFS, self.offsets, normal_steps)
        self.assertAlmostEqual(single[1, 0] / single[0, 0], 2.0, places=9)

    def test_error_at_a_reference_point_is_its_own_perturbation(self):
        mean, _, largest = alignment.combination_study(REFS, self.offsets, REFS)
        radii = np.linalg.norm(self.offsets, axis=2)
        np.testing.assert_allclose(mean, radii.mean(axis=1), rtol=1e-9)
        np.testing.assert_allclose(largest, radii.max(axis=1), rtol=1e-9)


if __name__ == "__main__":
    unittest.main()
