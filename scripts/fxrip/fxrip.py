#!/usr/bin/env python3
"""FXRIP: fragment translational and rotational velocities from flash X-ray images (thesis 5.5).

    /usr/bin/python3 scripts/fxrip/fxrip.py track --sequence seq.json --pick X,Y --method nrplus --out track.csv
    /usr/bin/python3 scripts/fxrip/fxrip.py align --image b.png --refs ... --target-refs ... --out b_aligned.png
    /usr/bin/python3 scripts/fxrip/fxrip.py alignment-error --refs X,Y X,Y X,Y --radius 5 --out error.csv

See docs/fxrip.md. Needs numpy and OpenCV (Debian: python3-numpy python3-opencv)."""
import os
import sys

# Run as a script from anywhere: the package is this file's folder, imported as fxrip from its parent.
sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
from fxrip.cli import main  # noqa: E402

if __name__ == "__main__":
    sys.exit(main())
