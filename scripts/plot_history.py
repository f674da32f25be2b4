#!/usr/bin/python3
"""Energies and momentum of a run against time, from its history.csv (docs/output.md).

Usage: scripts/plot_history.py HISTORY.csv [OUT.png]

Top: kinetic, internal, contact and total energy (and external work when the file has it); the
total's drift measures the scheme's energy error. Bottom: the momentum components. OUT.png
defaults to HISTORY.png next to the file. Runs headless (Agg backend).
"""
import argparse
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402  (the backend must be chosen first)

ENERGIES = ["kinetic_energy", "internal_energy", "contact_energy", "total_energy", "external_work"]
MOMENTA = ["momentum_x", "momentum_y", "momentum_z"]


def read_columns(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        sys.exit(f"{path}: no rows")
    missing = [c for c in ["time"] + ENERGIES[:4] + MOMENTA if c not in rows[0]]
    if missing:
        sys.exit(f"{path}: missing columns {', '.join(missing)} (expected an hvi history.csv)")
    return {name: [float(r[name]) for r in rows] for name in rows[0] if name in ["time"] + ENERGIES + MOMENTA}


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("history", help="history.csv of an hvi run")
    parser.add_argument("out", nargs="?", help="output PNG (default: next to the history)")
    args = parser.parse_args()
    out = args.out or os.path.splitext(args.history)[0] + ".png"

    data = read_columns(args.history)
    time = data["time"]
    fig, (energy, momentum) = plt.subplots(2, 1, sharex=True, figsize=(7.0, 6.4))
    for name in ENERGIES:
        if name in data:
            energy.plot(time, data[name], label=name.replace("_", " "))
    energy.set_ylabel("energy [J]")
    energy.legend(fontsize="small")
    energy.grid(True, alpha=0.3)
    for name in MOMENTA:
        momentum.plot(time, data[name], label=name.replace("_", " "))
    momentum.set_xlabel("time [s]")
    momentum.set_ylabel("momentum [kg m/s]")
    momentum.legend(fontsize="small")
    momentum.grid(True, alpha=0.3)
    fig.suptitle(os.path.basename(os.path.dirname(os.path.abspath(args.history))) or "history")
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    print(out)


if __name__ == "__main__":
    main()
