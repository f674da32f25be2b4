"""Final length and foot diameter of the Taylor bars that scripts/taylor_convergence.sh ran: a
markdown table on stdout, OUT/taylor_convergence.csv and OUT/taylor_convergence.png.

Usage: /usr/bin/python3 scripts/taylor_shape.py OUT RANKS --sph S1 S2 ... --fem S1 S2 ...
                                                [--compare DIR LABEL S1 S2 ...]
--compare adds the SPH runs DIR/sph_S1 ... of another setting (scripts/taylor_convergence.sh with
EXTRA_SPH_TOML) to the table and the plot as LABEL. The measurement is described in
scripts/taylor_convergence.sh.
"""
import argparse
import glob
import os

import h5py
import numpy as np

EXPERIMENT_LENGTH = 16.2e-3  # Johnson & Cook 1983, Wilkins & Guinan 1973 (decks/taylor_bar.toml)
EXPERIMENT_FOOT = 13.0e-3


def last_output(run_dir):
    files = sorted(glob.glob(os.path.join(run_dir, "output_*.h5")))
    if not files:
        raise SystemExit(f"taylor_shape: no output_*.h5 in {run_dir}")
    return files[-1]


def shape(method, spacing, run_dir):
    with h5py.File(last_output(run_dir), "r") as f:
        time = float(f.attrs["time"])
        if method == "fem":
            x = f["mesh/node_position"][()]
            half = 0.0
        else:
            x = f["particles/position"][()]
            half = 0.5 * spacing
    radius = np.hypot(x[:, 0], x[:, 1])
    return time, x[:, 2].max() + half, 2.0 * (radius.max() + half)


def energy_error(run_dir):
    import csv
    rows = list(csv.DictReader(open(os.path.join(run_dir, "history.csv"))))
    return max(abs(float(r["energy_error"])) for r in rows), int(rows[-1]["step"])


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("out")
    parser.add_argument("ranks")
    parser.add_argument("--sph", nargs="*", default=[])
    parser.add_argument("--fem", nargs="*", default=[])
    parser.add_argument("--compare", nargs="+", action="append", default=[], metavar="DIR LABEL S")
    args = parser.parse_args()
    rows = []
    runs = [("sph", "sph", args.out, args.sph), ("fem", "fem", args.out, args.fem)]
    runs += [("sph", c[1], c[0], c[2:]) for c in args.compare]
    for method, label, out, spacings in runs:
        for s in spacings:
            run_dir = os.path.join(out, f"{method}_{s}")
            time, length, foot = shape(method, float(s), run_dir)
            error, steps = energy_error(run_dir)
            seconds = int(open(run_dir + ".seconds").read())
            rows.append((label, float(s), time, length, foot, error, steps, seconds))

    print(f"\nTaylor bar, OFHC copper (linear hardening), 190 m/s, {args.ranks} ranks; "
          f"experiment {EXPERIMENT_LENGTH * 1e3:.1f} mm long, foot about {EXPERIMENT_FOOT * 1e3:.0f} mm\n")
    print("| run | spacing | t end | length | foot diameter | energy error | steps | wall |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- |")
    with open(os.path.join(args.out, "taylor_convergence.csv"), "w") as csv_file:
        csv_file.write("run,spacing,time,length,foot_diameter,energy_error,steps,wall_seconds\n")
        for method, s, time, length, foot, error, steps, seconds in rows:
            print(f"| {method} | {s * 1e3:.2f} mm | {time * 1e6:.0f} us | {length * 1e3:.2f} mm | "
                  f"{foot * 1e3:.2f} mm | {error:.1e} | {steps} | {seconds} s |")
            csv_file.write(f"{method},{s},{time},{length},{foot},{error},{steps},{seconds}\n")

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, 2, figsize=(10, 4))
    for ax, column, quantity, experiment in ((axes[0], 3, "final length (mm)", EXPERIMENT_LENGTH),
                                             (axes[1], 4, "foot diameter (mm)", EXPERIMENT_FOOT)):
        labels = list(dict.fromkeys(r[0] for r in rows))
        for label, marker in zip(labels, ("o-", "s-", "^--", "v--", "d--")):
            pts = sorted((r[1], r[column]) for r in rows if r[0] == label)
            ax.plot([p[0] * 1e3 for p in pts], [p[1] * 1e3 for p in pts], marker,
                    label=label.upper() if label in ("sph", "fem") else label)
        ax.axhline(experiment * 1e3, color="k", linestyle="--", label="experiment")
        ax.set_xlabel("spacing (mm)")
        ax.set_ylabel(quantity)
        ax.set_xlim(left=0)
        ax.grid(True)
        ax.legend(fontsize="small", loc="best")
    fig.suptitle("Taylor bar, copper, 190 m/s")
    fig.tight_layout()
    fig.savefig(os.path.join(args.out, "taylor_convergence.png"), dpi=120)


if __name__ == "__main__":
    main()
