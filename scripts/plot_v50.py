#!/usr/bin/python3
"""Residual velocity against impact speed from hvi v50's v50.csv, with the Recht-Ipson fit.

Usage: scripts/plot_v50.py V50.csv [OUT.png] [--reference V --reference-label TEXT]

Draws each run (perforating: its residual velocity; stopped: an open marker at 0), the bisection's
v50 (the csv's last row) and the Recht-Ipson curve v_r = a (v^p - v_bl^p)^(1/p): hvi v50's own fit
from v50_fit.csv next to the table when it is there, else one with p = 2 fitted here to the
perforating runs (two or more). With p = 2 the fit is linear, v_r^2 = a^2 v^2 - a^2 v_bl^2, so it
is a least-squares line through (v^2, v_r^2); a is m / (m + m_plug) when the plug takes all its
momentum from the impactor. --reference draws a measured ballistic limit (e.g.
the thesis's 560 m/s for the 6.5 mm MARS 300 plate) to compare with. Prints the fit's a and v_bl.
OUT.png defaults to V50.png next to the table. Runs headless (Agg backend); exit 2 on a bad table.
"""
import argparse
import csv
import math
import os
import sys


def read(path):
    try:
        rows = list(csv.DictReader(open(path)))
    except OSError as error:
        sys.exit(f"plot_v50.py: {path}: {error.strerror}")
    needed = {"speed_m_s", "perforated", "residual_velocity_m_s"}
    if not rows or not needed <= set(rows[0]):
        print(f"plot_v50.py: {path}: not a v50.csv of hvi v50 (needs the columns {', '.join(sorted(needed))})",
              file=sys.stderr)
        sys.exit(2)
    runs, v50 = [], None
    for row in rows:
        if row["speed_m_s"] == "v50":
            v50 = float(row["perforated"])
        else:
            runs.append((float(row["speed_m_s"]), row["perforated"] == "1", float(row["residual_velocity_m_s"])))
    return sorted(runs), v50


def recht_ipson(runs):
    """a and v_bl of v_r = a sqrt(v^2 - v_bl^2), least squares in (v^2, v_r^2); None below two runs."""
    points = [(v * v, r * r) for v, perforated, r in runs if perforated]
    if len(points) < 2:
        return None
    n = len(points)
    mx = sum(x for x, _ in points) / n
    my = sum(y for _, y in points) / n
    sxx = sum((x - mx) ** 2 for x, _ in points)
    if sxx == 0:
        return None
    slope = sum((x - mx) * (y - my) for x, y in points) / sxx
    intercept = my - slope * mx
    if slope <= 0 or intercept > 0:
        return None
    return math.sqrt(slope), math.sqrt(-intercept / slope)


def main():
    p = argparse.ArgumentParser(prog="plot_v50.py", description=__doc__.split("\n")[0])
    p.add_argument("table")
    p.add_argument("out", nargs="?")
    p.add_argument("--reference", type=float)
    p.add_argument("--reference-label", default="reference")
    args = p.parse_args()
    runs, v50 = read(args.table)
    fit = recht_ipson(runs)
    p_fit = 2.0
    fit_file = os.path.join(os.path.dirname(os.path.abspath(args.table)), "v50_fit.csv")
    if os.path.isfile(fit_file):
        given = {row["quantity"]: float(row["value"]) for row in csv.DictReader(open(fit_file))}
        if "recht_ipson_a" in given:
            fit, p_fit = (given["recht_ipson_a"], given["recht_ipson_v_bl"]), given["recht_ipson_p"]

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6.4, 4.4))
    perforating = [(v, r) for v, hit, r in runs if hit]
    stopped = [v for v, hit, _ in runs if not hit]
    if perforating:
        ax.plot(*zip(*perforating), "o", color="C0", label="perforated: residual velocity")
    if stopped:
        ax.plot(stopped, [0] * len(stopped), "o", mfc="none", color="C3", label="stopped")
    top = max([v for v, _, _ in runs] + [args.reference or 0])
    if fit:
        a, v_bl = fit
        speeds = [v_bl + (top - v_bl) * k / 200 for k in range(201)]
        ax.plot(speeds, [a * max(v**p_fit - v_bl**p_fit, 0) ** (1 / p_fit) for v in speeds], "-", color="C0",
                label=f"Recht-Ipson fit: a = {a:.3f}, p = {p_fit:.2f}, $v_{{bl}}$ = {v_bl:.1f} m/s")
        print(f"plot_v50.py: Recht-Ipson fit to {len(perforating)} perforating runs: a = {a:.6g}, v_bl = {v_bl:.6g} m/s"
              + ("" if p_fit == 2.0 else f", p = {p_fit:.6g} (hvi v50's)"))
    if v50 is not None:
        ax.axvline(v50, color="k", linestyle="--", linewidth=1, label=f"bisection: $v_{{50}}$ = {v50:g} m/s")
    if args.reference is not None:
        ax.axvline(args.reference, color="C2", linestyle=":", linewidth=1.5,
                   label=f"{args.reference_label}: {args.reference:g} m/s")
    ax.set_xlabel("impact speed v (m/s)")
    ax.set_ylabel("residual velocity $v_r$ (m/s)")
    ax.set_xlim(0, top * 1.05)
    ax.set_ylim(bottom=0)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8, loc="upper left")
    fig.tight_layout()
    out = args.out or os.path.splitext(args.table)[0] + ".png"
    fig.savefig(out, dpi=120)
    print(out)


if __name__ == "__main__":
    main()
