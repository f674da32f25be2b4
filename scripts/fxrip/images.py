"""Reading and writing greyscale PNG radiographs."""
import os

import cv2
import numpy as np

from fxrip.errors import InputError


def read_grey(path):
    """An 8- or 16-bit greyscale PNG as float64 in [0, 1] (the full range of its bit depth)."""
    if not os.path.isfile(path):
        raise InputError(f"{path}: no such image file")
    image = cv2.imread(path, cv2.IMREAD_UNCHANGED)
    if image is None:
        raise InputError(f"{path}: not a readable image (expected an 8- or 16-bit greyscale PNG)")
    if image.ndim != 2:
        raise InputError(f"{path}: has {image.shape[2]} channels, expected a greyscale PNG")
    if image.dtype == np.uint8:
        return image.astype(np.float64) / 255.0
    if image.dtype == np.uint16:
        return image.astype(np.float64) / 65535.0
    raise InputError(f"{path}: pixel type {image.dtype}, expected 8- or 16-bit greyscale")


def to_uint8(image):
    """Stretches an image linearly to 0..255. OpenCV's non-local means and Canny work on 8 bits, and
    stretching makes the denoising strength and the Canny threshold mean the same for 8-bit and
    16-bit input and for a dim or a bright exposure (a 12-bit camera stored in 16 bits fills 1/16)."""
    low, high = float(image.min()), float(image.max())
    if high <= low:
        return np.zeros(image.shape, np.uint8)
    return np.round((image - low) * (255.0 / (high - low))).astype(np.uint8)


def write_png(path, image, bits=8):
    """Writes a [0, 1] float image as an 8- or 16-bit greyscale PNG (a uint8 image as it is)."""
    if image.dtype != np.uint8:
        top = 255 if bits == 8 else 65535
        image = np.round(np.clip(image, 0.0, 1.0) * top).astype(np.uint8 if bits == 8 else np.uint16)
    if not cv2.imwrite(path, image):
        raise InputError(f"{path}: cannot write the image")
