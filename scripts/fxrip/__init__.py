"""FXRIP: fragment velocities from flash X-ray (FXR) images of an impact (thesis chapter 5.5).

Modules by concern: images (PNG input), sequence (times, pixel scale, reference markers), enhance
(noise reduction and Canny edges, 5.5.1), alignment (affine alignment and its error estimate, 5.5.2),
outline (fragment outline, star-convex simplification, area-weighted discretisation, 5.5.3), matching
(PMA with Kabsch and the nearest-neighbour algorithm with BMS, NR and NR+, 5.5.3), tracking (velocities
from a sequence), cli (the command line behind fxrip.py) and synthetic (radiographs of known motion).
"""
