#!/usr/bin/python3
"""A metric against a varied key from `hvi sweep`'s sweep.csv (docs/sweep.md).

Usage: scripts/plot_sweep.py SWEEP.csv --x NAME --y METRIC [--by NAME] [--out OUT.png]
       [--reference X,Y ... --reference-label TEXT]

One line per value of --by (or one line), the cases that failed left out. The y axis takes the
metric's unit from a case's metrics.csv (docs/output.md), found next to the table (case_NNN/).
--reference draws measured points (the thesis's, an experiment's) to compare with. OUT.png
defaults to SWEEP_<y>.png next to the table. Prints each line's points. Runs headless (Agg);
exit 2 on a bad table or an unknown column.
"""
import argparse
import csv
import glob
import os
import sys


def fail(message):
    print(f"plot_sweep.py: error: {message}", file=sys.stderr)
    sys.exit(2)


def unit_of(table, metric):
    for path in sorted(glob.glob(os.path.join(os.path.dirname(os.path.abspath(table)), "case_*", "metrics.csv"))):
        for row in csv.DictReader(open(path)):
            if row.get("metric") == metric:
                return row.get("unit", "")
    return ""


def main():
    p = argparse.ArgumentParser(prog="plot_sweep.py", description=__doc__.split("\n")[0])
    p.add_argument("table")
    p.add_argument("--x", required=True)
    p.add_argument("--y", required=True)
    p.add_argument("--by")
    p.add_argument("--out")
    p.add_argument("--reference", nargs="*", default=[])
    p.add_argument("--reference-label", default="reference")
    args = p.parse_args()
    try:
        rows = list(csv.DictReader(open(args.table)))
    except OSError as error:
        fail(f"{args.table}: {error.strerror}")
    if not rows or "exit_code" not in rows[0]:
        fail(f"{args.table}: not a sweep.csv of hvi sweep (no exit_code column)")
    for column in filter(None, (args.x, args.y, args.by)):
        if column not in rows[0]:
            fail(f"{args.table} has no column '{column}' (it has: {', '.join(rows[0])})")

    def number(text):
        try:
            return float(text)
        except ValueError:
            return None

    series = {}
    for row in rows:
        x, y = number(row[args.x]), number(row[args.y])
        if row["exit_code"] != "0" or x is None or y is None:
            continue
        series.setdefault(row[args.by] if args.by else "", []).append((x, y))
    if not series:
        fail(f"{args.table}: no finished case has a number for both {args.x} and {args.y}")
    reference = []
    for point in args.reference:
        try:
            reference.append(tuple(float(v) for v in point.split(",")))
        except ValueError:
            fail(f"--reference: expected X,Y, got '{point}'")

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6.4, 4.4))
    for key, points in series.items():
        points.sort()
        label = f"{args.by} = {key}" if args.by else args.y
        ax.plot(*zip(*points), "o-", label=label)
        print(f"plot_sweep.py: {label}: " + ", ".join(f"({x:g}, {y:g})" for x, y in points))
    if reference:
        ax.plot(*zip(*sorted(reference)), "ks", mfc="none", label=args.reference_label)
    unit = unit_of(args.table, args.y)
    ax.set_xlabel(args.x)
    ax.set_ylabel(f"{args.y} ({unit})" if unit and unit != "1" else args.y)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    out = args.out or os.path.splitext(args.table)[0] + f"_{args.y}.png"
    fig.savefig(out, dpi=120)
    print(out)


if __name__ == "__main__":
    main()
