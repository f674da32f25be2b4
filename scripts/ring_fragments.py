"""Fragments of the rings that scripts/ring_convergence.sh ran: a markdown table on stdout (one row per
run, one summary row per spacing), OUT/ring_fragments.csv and OUT/ring_fragments.png.

Usage: /usr/bin/python3 scripts/ring_fragments.py OUT --spacings S1 S2 ... --seeds K1 K2 ...
                                                 [--ring-mass M]
Reads OUT/ring_S_seedK/fragments_*.csv (hvi's fragment tables, one per field output; a run that is
not there is listed as not run). At the last
output: the fragments (at least 2 particles, decks/ring_2x1.toml [fragments] dust), those of at least
1 g, the mass they hold as a share of the ring's M (default 0.213 kg, decks/ring_2x1.toml), the largest,
the fastest fragment of at least 1 g, and the first output at which the ring is in two pieces of 1 g
or more. The PNG shows the cumulative distribution N(>=m) / M (thesis Fig. 6.8 normalises by the
expected mass) of each spacing, the seeds pooled, with Mott's distribution for a ring
N(>=m) = N exp(-m / mu) (one-dimensional fragmentation: the pieces span the wall and the height, so
the breaks fall at random along the circumference) for the same number N and mean mass mu.
"""
import argparse
import csv
import glob
import math
import os
import statistics

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402  (the backend must be chosen first)


def tables(run_dir):
    found = sorted(glob.glob(os.path.join(run_dir, "fragments_*.csv")))
    if not found:
        raise SystemExit(f"ring_fragments: no fragments_*.csv in {run_dir}")
    return found


def read(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def run_row(run_dir, ring_mass):
    paths = tables(run_dir)
    last = read(paths[-1])
    masses = sorted((float(f["mass"]) for f in last), reverse=True)
    pieces = [m for m in masses if m >= 1e-3]
    speeds = [float(f["speed"]) for f in last if float(f["mass"]) >= 1e-3]
    split = None
    for path in paths:
        if sum(1 for f in read(path) if float(f["mass"]) >= 1e-3) >= 2:
            split = os.path.basename(path)
            break
    history = read(os.path.join(run_dir, "history.csv"))
    return {
        "fragments": len(masses),
        "pieces": len(pieces),
        "held": sum(masses) / ring_mass,
        "largest": masses[0] if masses else 0.0,
        "mean": statistics.mean(pieces) if pieces else 0.0,
        "fastest": max(speeds, default=0.0),
        "split": split,
        "time": float(history[-1]["time"]),
        "energy_error": max(abs(float(r["energy_error"])) for r in history),
        "masses": masses,
    }


def spread(values):
    return f"{statistics.mean(values):.1f} ({min(values):.1f}-{max(values):.1f})"


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("out")
    parser.add_argument("--spacings", nargs="+", required=True)
    parser.add_argument("--seeds", nargs="+", required=True)
    parser.add_argument("--ring-mass", type=float, default=0.213)
    args = parser.parse_args()

    print("| spacing (mm) | seed | fragments | of >= 1 g | mass held | largest (g) | mean >= 1 g (g) "
          "| fastest (m/s) | two pieces at | energy error |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    rows, pooled = [], {}
    for s in args.spacings:
        group = []
        for k in args.seeds:
            run_dir = os.path.join(args.out, f"ring_{s}_seed{k}")
            if not os.path.isdir(run_dir):
                print(f"| {1e3 * float(s):g} | {k} | not run | | | | | | | |")
                continue
            r = run_row(run_dir, args.ring_mass)
            group.append(r)
            rows.append((s, k, r))
            print(f"| {1e3 * float(s):g} | {k} | {r['fragments']} | {r['pieces']} | {100 * r['held']:.1f} % "
                  f"| {1e3 * r['largest']:.1f} | {1e3 * r['mean']:.1f} | {r['fastest']:.0f} | {r['split']} "
                  f"| {r['energy_error']:.1e} |")
        pooled[s] = group
        if len(group) > 1:
            print(f"| {1e3 * float(s):g} | mean (range) | {spread([g['fragments'] for g in group])} "
                  f"| {spread([g['pieces'] for g in group])} | {spread([100 * g['held'] for g in group])} % "
                  f"| {spread([1e3 * g['largest'] for g in group])} | {spread([1e3 * g['mean'] for g in group])} "
                  f"| {spread([g['fastest'] for g in group])} | | |")

    with open(os.path.join(args.out, "ring_fragments.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["spacing", "seed", "fragments", "fragments_1g", "mass_held", "largest", "mean_1g",
                    "fastest_1g", "time"])
        for s, k, r in rows:
            w.writerow([s, k, r["fragments"], r["pieces"], f"{r['held']:.4f}", f"{r['largest']:.5e}",
                        f"{r['mean']:.5e}", f"{r['fastest']:.1f}", f"{r['time']:.6e}"])

    fig, ax = plt.subplots(figsize=(6.4, 4.8))
    for i, (s, group) in enumerate(pooled.items()):
        color = f"C{i}"
        masses = sorted((m for g in group for m in g["masses"]), reverse=True)
        if not masses:
            continue
        scale = 1.0 / (len(group) * args.ring_mass)  # per run and per kg of ring
        grams = [1e3 * m for m in masses]
        ax.step(grams, [(n + 1) * scale for n in range(len(masses))], where="post", color=color,
                label=f"{1e3 * float(s):g} mm ({len(group)} seed{'s' if len(group) > 1 else ''})")
        mu = statistics.mean(masses)
        m_axis = [grams[-1] * (grams[0] / grams[-1]) ** (j / 60) for j in range(61)] if grams[-1] > 0 else grams
        ax.plot(m_axis, [len(masses) * scale * math.exp(-1e-3 * m / mu) for m in m_axis], "--", color=color,
                linewidth=0.8, label=f"Mott, N exp(-m/mu), mu {1e3 * mu:.1f} g")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("fragment mass m [g]")
    ax.set_ylabel("N(>=m) / M [1/kg]")
    ax.set_title("ring 2:1, cumulative fragment mass distribution at the end")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    png = os.path.join(args.out, "ring_fragments.png")
    fig.savefig(png, dpi=120)
    print(png)


if __name__ == "__main__":
    main()
