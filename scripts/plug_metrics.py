#!/usr/bin/python3
"""The plug's edge over time in runs of scripts/plug_suspects.sh (docs/measurements.md "Why the
plate dishes"). For each field output of each run: the surrogate's mean axial velocity; the plate's
eroded elements, and how many of those are in the ring; in the ring of plate elements whose initial axis distance is 3.3-4.5 mm (the
surrogate's radius 3.81 mm, where a plug's edge shears) the largest and mean plastic strain, the
largest damage and the median triaxiality -p/sigma_eq of its plastic elements; the plug's lead, the
axial velocity of the plate's core (r0 < 2.5 mm) less that of the plate at 5.5-7 mm (0 when the plate
dishes as one, the surrogate's velocity for a sheared-out plug); and the back face's deflection at
the axis. Then, from history.csv, where the surrogate's kinetic energy has gone at the end of each
run: its own internal energy, the plate's kinetic and internal energy, and the energy of eroded
elements.

Usage: /usr/bin/python3 scripts/plug_metrics.py OUT VARIANT...   (reads OUT/VARIANT/out/output_*.h5)
"""
import csv
import glob
import sys

import h5py
import numpy as np

SURROGATE, PLATE = 0, 1
RING = (3.3e-3, 4.5e-3)
CORE, OUTER = 2.5e-3, (5.5e-3, 7.0e-3)
PLATE_BACK = -6.5e-3


def node_mean(values, mass, nodes):
    return float(np.sum(values[nodes] * mass[nodes]) / np.sum(mass[nodes])) if nodes.any() else float("nan")


def rows(folder):
    for name in sorted(glob.glob(folder + "/output_*.h5")):
        with h5py.File(name, "r") as f:
            m = f["mesh"]
            conn = m["connectivity"][()]
            x = m["node_position"][()]
            x0 = x - m["node_displacement"][()]
            v = m["node_velocity"][()]
            mass = m["node_mass"][()]
            body = m["element_body"][()]
            eroded = m["eroded"][()]
            strain = m["element_plastic_strain"][()]
            damage = m["element_damage"][()]
            mises = m["element_von_mises"][()]
            eta = np.where(mises > 0, -m["element_pressure"][()] / np.maximum(mises, 1.0), 0.0)
            centre0 = x0[conn].mean(axis=1)
            r0 = np.hypot(centre0[:, 0], centre0[:, 1])
            plate = body == PLATE
            surrogate_nodes = np.zeros(len(x), bool)
            surrogate_nodes[conn[body == SURROGATE].ravel()] = True
            # Nodes of eroded elements keep their mass and ride on with the surrogate: only nodes of
            # elements still in the plate count for its motion.
            plate_nodes = np.zeros(len(x), bool)
            plate_nodes[conn[plate & (eroded == 0)].ravel()] = True
            node_r0 = np.hypot(x0[:, 0], x0[:, 1])
            in_ring = plate & (r0 >= RING[0]) & (r0 < RING[1])
            ring = in_ring & (eroded == 0)
            plastic = ring & (strain > 0.1)
            core_v = node_mean(v[:, 2], mass, plate_nodes & (node_r0 < CORE))
            outer_v = node_mean(v[:, 2], mass, plate_nodes & (node_r0 >= OUTER[0]) & (node_r0 < OUTER[1]))
            back = plate_nodes & (node_r0 < 0.8e-3) & (np.abs(x0[:, 2] - PLATE_BACK) < 1e-6)
            yield {
                "t_us": f.attrs["time"] * 1e6,
                "v_surrogate": node_mean(v[:, 2], mass, surrogate_nodes),
                "plate_eroded": int(np.sum(plate & (eroded > 0))),
                "ring_eroded": int(np.sum(in_ring & (eroded > 0))),
                "ring_elements": int(np.sum(in_ring)),
                "ring_strain_max": float(strain[ring].max()) if ring.any() else float("nan"),
                "ring_strain_mean": float(strain[ring].mean()) if ring.any() else float("nan"),
                "ring_damage_max": float(damage[ring].max()) if ring.any() else float("nan"),
                "ring_eta_median": float(np.median(eta[plastic])) if plastic.any() else float("nan"),
                "plug_lead": core_v - outer_v,
                "back_uz_mm": node_mean(x[:, 2] - x0[:, 2], mass, back) * 1e3,
            }


def energy_at_end(folder):
    with open(folder + "/history.csv") as f:
        last = list(csv.DictReader(f))[-1]
    return {k: float(last[k]) for k in ("time", "kinetic_energy_surrogate", "internal_energy_surrogate",
                                        "kinetic_energy_plate", "internal_energy_plate", "eroded_energy")}


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    out = sys.argv[1]
    print(f"{'variant':20s} {'t us':>5s} {'v_imp':>6s} {'eroded':>6s} {'in ring':>9s} {'ring ep max':>11s} {'mean':>5s} "
          f"{'D max':>5s} {'eta med':>7s} {'plug lead':>9s} {'back uz mm':>10s}")
    for variant in sys.argv[2:]:
        found = False
        for row in rows(f"{out}/{variant}/out"):
            found = True
            print(f"{variant:20s} {row['t_us']:5.1f} {row['v_surrogate']:6.0f} {row['plate_eroded']:6d} "
                  f"{row['ring_eroded']:4d}/{row['ring_elements']:<4d} {row['ring_strain_max']:11.3f} {row['ring_strain_mean']:5.3f} {row['ring_damage_max']:5.3f} "
                  f"{row['ring_eta_median']:7.2f} {row['plug_lead']:9.1f} {row['back_uz_mm']:10.3f}")
        if not found:
            print(f"{variant:20s} not run")
    print(f"\n{'variant':20s} {'t us':>5s} {'surrogate KE J':>14s} {'IE J':>6s} {'plate KE J':>10s} {'IE J':>6s} "
          f"{'eroded J':>8s}")
    for variant in sys.argv[2:]:
        try:
            e = energy_at_end(f"{out}/{variant}/out")
        except (OSError, IndexError):
            continue
        print(f"{variant:20s} {e['time'] * 1e6:5.1f} {e['kinetic_energy_surrogate']:14.0f} "
              f"{e['internal_energy_surrogate']:6.0f} {e['kinetic_energy_plate']:10.0f} "
              f"{e['internal_energy_plate']:6.0f} {e['eroded_energy']:8.0f}")


if __name__ == "__main__":
    main()
