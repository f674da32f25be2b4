"""Noise reduction and Canny edges (5.5.1)."""
import unittest

import cv2
import numpy as np

from fxrip import enhance


def noisy_square(seed=5):
    image = np.full((120, 120), 200.0)
    image[40:80, 40:80] = 60.0
    image += np.random.default_rng(seed).normal(0, 12, image.shape)
    return np.clip(image, 0, 255).astype(np.uint8)


class Denoise(unittest.TestCase):
    def test_parameters_follow_the_strength(self):
        self.assertEqual(enhance.nlm_parameters(10)[:2], (3, 21))
        self.assertEqual(enhance.nlm_parameters(50)[:2], (9, 35))
        self.assertAlmostEqual(enhance.nlm_parameters(50)[2], 17.5)

    def test_both_methods_reduce_the_noise_of_a_flat_region(self):
        image = noisy_square()
        for method, strength in (("nlm", 30), ("gaussian", 7)):
            flat = enhance.denoise(image, method, strength)[5:35, 5:35].astype(float)
            self.assertLess(flat.std(), 0.5 * image[5:35, 5:35].astype(float).std(), msg=method)

    def test_strength_zero_leaves_the_image(self):
        image = noisy_square()
        self.assertIs(enhance.denoise(image, "nlm", 0), image)


class Edges(unittest.TestCase):
    def test_square_outline_is_one_closed_contour_pair(self):
        edges = enhance.closed_edges(enhance.edges(enhance.denoise(noisy_square(), "nlm", 30), 35))
        contours, _ = cv2.findContours(edges, cv2.RETR_LIST, cv2.CHAIN_APPROX_NONE)
        areas = sorted(abs(cv2.contourArea(c)) for c in contours if abs(cv2.contourArea(c)) > 50)
        self.assertEqual(len(areas), 2)  # the outer and inner side of the edge band
        self.assertLess(abs(np.sqrt(areas[0]) - 40), 3)
        self.assertLess(abs(np.sqrt(areas[1]) - 40), 3)

    def test_higher_threshold_keeps_fewer_edges(self):
        image = enhance.denoise(noisy_square(), "nlm", 10)
        self.assertGreater((enhance.edges(image, 20) > 0).sum(), (enhance.edges(image, 50) > 0).sum())


if __name__ == "__main__":
    unittest.main()
