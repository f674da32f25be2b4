"""Noise reduction and edge detection (thesis 5.5.1)."""
import cv2
import numpy as np

# Buades, Coll and Morel's parameters for grey images (thesis ref. [34]; the IPOL "Non-local means
# denoising" table): for a noise level sigma up to the bound, the patch side, the search window side
# and the filter parameter h as a multiple of sigma. The thesis's user sets one strength and the two
# sizes follow from it; we read the strength as that sigma (in 8-bit grey levels, 0..100).
_NLM_TABLE = ((15.0, 3, 21, 0.40), (30.0, 5, 21, 0.40), (45.0, 7, 35, 0.35), (75.0, 9, 35, 0.35),
              (float("inf"), 11, 35, 0.30))


def nlm_parameters(strength):
    """(patch side, search side, h) for a non-local means strength (5.5.1, "Noise reduction")."""
    for bound, patch, search, factor in _NLM_TABLE:
        if strength <= bound:
            return patch, search, factor * strength
    raise AssertionError("the table ends with an infinite bound")


def denoise(image8, method, strength):
    """Non-local means or Gaussian noise reduction of an 8-bit image; method "none" or strength 0
    leaves it as is.

    Non-local means: strength is the noise level of nlm_parameters. Gaussian: strength is the kernel
    side in pixels (the thesis's "filter size", 0..40), the standard deviation OpenCV's rule for that
    side, so that every size has the same relative variance, as in the thesis's Fig. 5.7."""
    if strength <= 0 or method == "none":
        return image8
    if method == "nlm":
        patch, search, h = nlm_parameters(strength)
        return cv2.fastNlMeansDenoising(image8, None, h=h, templateWindowSize=patch, searchWindowSize=search)
    if method == "gaussian":
        side = 2 * int(strength // 2) + 1
        return cv2.GaussianBlur(image8, (side, side), 0)
    raise ValueError(f"unknown denoising method {method!r}")


def edges(image8, c2):
    """Canny edges with the thesis's one-parameter choice c1 = 0.5 c2 (5.5.1, "Canny edge detection");
    c2 between 20 and 50 suits its radiographs. The thesis lists Canny's step (i) as a Gaussian blur
    "with a strength of five"; OpenCV's Canny starts at the Sobel gradient (ii), so the 5x5 blur is
    done here. A binary uint8 image, 255 on edges."""
    blurred = cv2.GaussianBlur(image8, (5, 5), 0)
    return cv2.Canny(blurred, 0.5 * c2, c2, L2gradient=True)


def closed_edges(edge_image):
    """Edges with gaps of a pixel closed (a 3x3 closing), so that a fragment's outline is a closed
    curve for the contour search even where Canny's hysteresis dropped a weak pixel."""
    return cv2.morphologyEx(edge_image, cv2.MORPH_CLOSE, np.ones((3, 3), np.uint8))
