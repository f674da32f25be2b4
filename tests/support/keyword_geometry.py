#!/usr/bin/env python3
"""Writes the geometry of an hvi field output as LS-DYNA keyword cards (for tests/integration/
convert_lsdyna.sh): *NODE and *ELEMENT_SOLID for the FE bodies, *NODE and *ELEMENT_SPH for the
particles, part id = the deck's body index + 1, node and element ids = hvi's ids + 1 (FE nodes
first, then one node per particle). Optional *SET_NODE_LIST sets of the FE nodes inside boxes.

The file's length unit is 10^--length-exp m, its mass unit 10^--mass-exp kg. Fixed-width cards
(I8, E16 for *NODE: 10 digits; I8 for elements) unless --free: then comma-separated, each number the
shortest decimal that reads back as the output's double, its exponent shifted in the text (so a
reader that shifts it back, as hvi convert does, gets the same bits).

--particle-csv FILE --density RHO also writes the particles as the CSV of an hvi particle_file shape
(x,y,z,volume with volume = mass / RHO, in SI), the file hvi convert makes of *ELEMENT_SPH.

usage: keyword_geometry.py OUTPUT.h5 OUT.k [--length-exp N] [--mass-exp N] [--free]
                           [--particle-csv FILE --density RHO]
                           [--node-set SID:xmin,xmax,ymin,ymax,zmin,zmax ...]
"""
import argparse
import sys
from decimal import Decimal

import h5py
import numpy as np


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("output")
    parser.add_argument("out")
    parser.add_argument("--length-exp", type=int, default=0)
    parser.add_argument("--mass-exp", type=int, default=0)
    parser.add_argument("--free", action="store_true")
    parser.add_argument("--node-set", action="append", default=[])
    parser.add_argument("--particle-csv")
    parser.add_argument("--density", type=float)
    args = parser.parse_args()

    lines = ["$ geometry of %s, written by tests/support/keyword_geometry.py" % args.output, "*NODE"]

    def exact(value, exponent):
        return str(Decimal(repr(float(value))).scaleb(-exponent))

    def node(nid, x):
        if args.free:
            return "%d,%s" % (nid, ",".join(exact(c, args.length_exp) for c in x))
        x = x / 10.0 ** args.length_exp
        return "%8d%16.9e%16.9e%16.9e" % (nid, x[0], x[1], x[2])

    with h5py.File(args.output, "r") as f:
        fe_nodes = 0
        if "mesh" in f:
            order = np.argsort(f["mesh/node_id"][()])
            ids = f["mesh/node_id"][()]
            x = f["mesh/node_position"][()]
            for row in order:
                lines.append(node(int(ids[row]) + 1, x[row]))
            fe_nodes = len(ids)
        if "particles" in f:
            order = np.argsort(f["particles/id"][()])
            pid = f["particles/id"][()]
            px = f["particles/position"][()]
            for row in order:
                lines.append(node(fe_nodes + int(pid[row]) + 1, px[row]))
        if "mesh" in f:
            lines.append("*ELEMENT_SOLID")
            eid = f["mesh/element_id"][()]
            body = f["mesh/element_body"][()]
            conn = f["mesh/connectivity"][()]
            for row in np.argsort(eid):
                nodes = [int(ids[c]) + 1 for c in conn[row]]
                values = [int(eid[row]) + 1, int(body[row]) + 1] + nodes
                lines.append(",".join(map(str, values)) if args.free else "".join("%8d" % v for v in values))
        if "particles" in f:
            lines.append("*ELEMENT_SPH")
            pbody = f["particles/body"][()]
            mass = f["particles/mass"][()]
            for row in np.argsort(pid):
                n = fe_nodes + int(pid[row]) + 1
                if args.free:
                    lines.append("%d,%d,%s" % (n, pbody[row] + 1, exact(mass[row], args.mass_exp)))
                else:
                    lines.append("%8d%8d%16.9e" % (n, pbody[row] + 1, mass[row] / 10.0 ** args.mass_exp))
            if args.particle_csv:
                with open(args.particle_csv, "w") as csv:
                    csv.write("x,y,z,volume\n")
                    for row in np.argsort(pid):
                        x_row = [repr(float(c)) for c in px[row]]
                        csv.write(",".join(x_row + [repr(float(mass[row]) / args.density)]) + "\n")
        for spec in args.node_set:
            sid, box = spec.split(":")
            lo_hi = [float(v) for v in box.split(",")]
            inside = np.all([(x[:, d] >= lo_hi[2 * d]) & (x[:, d] <= lo_hi[2 * d + 1]) for d in range(3)], axis=0)
            members = sorted(int(ids[r]) + 1 for r in np.nonzero(inside)[0])
            if not members:
                sys.exit("keyword_geometry.py: node set %s is empty" % sid)
            lines += ["*SET_NODE_LIST", "%10d" % int(sid)]
            for k in range(0, len(members), 8):
                lines.append("".join("%10d" % n for n in members[k:k + 8]))
    with open(args.out, "w") as out:
        out.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
