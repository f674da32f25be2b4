#!/usr/bin/python3
"""Cumulative fragment mass distribution, as thesis Fig. 6.8 (section 6.1.3).

Usage: scripts/plot_fragments.py FRAGMENTS.csv [OUT.png] [--expected-mass M]

FRAGMENTS.csv is a fragment table written by hvi (fragments_*.csv, `hvi fragments`: columns
fragment, particles, mass, ...; masses in kg) or its distribution (<table>_distribution.csv:
mass, count_greater_or_equal). Plots N(>=m), the number of fragments of mass m or more, against
m in grams, both axes logarithmic. With --expected-mass M (kg) the count is divided by M: the
thesis normalises by the mass that should have been found, not by the mass that was, so that
runs (or experiments) that lost different amounts of dust compare fairly. OUT.png defaults to
FRAGMENTS.png next to the table. Runs headless (Agg backend).
"""
import argparse
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402  (the backend must be chosen first)


def read_distribution(path):
    """(masses in kg, counts N(>=m)), largest mass first."""
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if rows and "count_greater_or_equal" in rows[0]:
        pairs = [(float(r["mass"]), int(r["count_greater_or_equal"])) for r in rows]
        pairs.sort(key=lambda p: -p[0])
        return [p[0] for p in pairs], [p[1] for p in pairs]
    if rows and "mass" not in rows[0]:
        sys.exit(f"{path}: no 'mass' column (expected an hvi fragment table)")
    masses = sorted((float(r["mass"]) for r in rows), reverse=True)
    # Equal masses share one point: the count including all of them.
    points = [(m, i + 1) for i, m in enumerate(masses) if i + 1 == len(masses) or masses[i + 1] != m]
    return [p[0] for p in points], [p[1] for p in points]


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("table", help="fragment table or distribution CSV")
    parser.add_argument("out", nargs="?", help="output PNG (default: next to the table)")
    parser.add_argument("--expected-mass", type=float, help="expected total mass M (kg): plot N / M")
    args = parser.parse_args()
    if args.expected_mass is not None and not args.expected_mass > 0:
        sys.exit("--expected-mass must be positive")
    out = args.out or os.path.splitext(args.table)[0] + ".png"

    masses, counts = read_distribution(args.table)
    fig, ax = plt.subplots(figsize=(6.4, 4.8))
    if masses:
        grams = [1e3 * m for m in masses]
        y = [n / args.expected_mass for n in counts] if args.expected_mass else counts
        # N(>=m) is a step function: constant between fragment masses, rising at each one.
        ax.step(grams, y, where="post", marker=".", label=os.path.basename(args.table))
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.legend()
    else:
        ax.text(0.5, 0.5, "no fragments", transform=ax.transAxes, ha="center")
    ax.set_xlabel("fragment mass m [g]")
    ax.set_ylabel("N(>=m) / M [1/kg]" if args.expected_mass else "number of fragments N(>=m)")
    ax.set_title("cumulative fragment mass distribution")
    ax.grid(True, which="both", alpha=0.3)
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    print(out)


if __name__ == "__main__":
    main()
