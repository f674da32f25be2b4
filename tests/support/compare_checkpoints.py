#!/usr/bin/python3
"""Compares two hvi checkpoints of the same run made on different rank counts, bit for bit.

Usage: compare_checkpoints.py A.h5 B.h5

Rows are written in partition order, so each group with an `id` dataset (state: particles,
mesh_nodes, mesh_elements) is put in id order first; then every dataset of the group must hold the
same bytes, but for the columns that name a rank (PARTITION). The clock (step, time, dt, dt_prev) must be equal too. The ledger's attributes (energy
sums such as contact_work) are sums over ranks, added in an order that depends on the rank count:
they are printed with their relative difference and do not decide. Exit 0: the same bits; 1: not;
2: the files cannot be compared.
"""
import sys

import h5py
import numpy as np

CLOCK = ("step", "time", "dt", "dt_prev")
PARTITION = ("tie_rank",)  # the rank owning a tied particle's element


def by_id(group):
    order = np.argsort(group["id"][()], kind="stable")
    return {name: group[name][()][order] for name in group
            if isinstance(group[name], h5py.Dataset) and name not in PARTITION}


def main(a_path, b_path):
    with h5py.File(a_path, "r") as a, h5py.File(b_path, "r") as b:
        differ = []
        groups = [name for name in a if isinstance(a[name], h5py.Group) and "id" in a[name]]
        if sorted(groups) != sorted(name for name in b if isinstance(b[name], h5py.Group) and "id" in b[name]):
            print("the files hold different groups")
            return 2
        rows = 0
        for name in groups:
            da, db = by_id(a[name]), by_id(b[name])
            if sorted(da) != sorted(db):
                print(f"{name}: different datasets")
                return 2
            for column, va in da.items():
                vb = db[column]
                rows = max(rows, len(va))
                if va.shape != vb.shape or va.dtype != vb.dtype:
                    differ.append(f"{name}/{column}: shape {va.shape} {va.dtype} vs {vb.shape} {vb.dtype}")
                elif va.tobytes() != vb.tobytes():
                    flat_a, flat_b = va.reshape(len(va), -1), vb.reshape(len(vb), -1)
                    bad = np.any(flat_a.view(np.uint8).reshape(len(va), -1) != flat_b.view(np.uint8).reshape(len(vb), -1), axis=1)
                    worst = ""
                    if np.issubdtype(va.dtype, np.floating):
                        scale = max(float(np.max(np.abs(flat_a))), 1e-300)
                        worst = f", largest difference {float(np.max(np.abs(flat_a - flat_b))) / scale:.1e} of the largest value"
                    differ.append(f"{name}/{column}: {int(bad.sum())} of {len(va)} rows differ{worst}")
        for key in CLOCK:
            if key in a.attrs and a.attrs[key] != b.attrs.get(key):
                differ.append(f"clock {key}: {a.attrs[key]!r} vs {b.attrs.get(key)!r}")
        for key in sorted(a.attrs):
            if key in CLOCK or key in ("ranks", "meta_checksum", "hvi_version") or key not in b.attrs:
                continue
            x, y = a.attrs[key], b.attrs[key]
            if isinstance(x, (float, np.floating)) and x != y:
                print(f"   (ledger {key}: {x!r} vs {y!r}, relative {abs(x - y) / max(abs(x), abs(y)):.1e})")
        if differ:
            print("\n".join(differ))
            return 1
        print(f"the same bits: {len(groups)} groups, up to {rows} rows, step {a.attrs.get('step')}")
        return 0


if __name__ == "__main__":
    if len(sys.argv) != 3:
        print(__doc__)
        sys.exit(2)
    try:
        sys.exit(main(sys.argv[1], sys.argv[2]))
    except (OSError, KeyError) as error:
        print(f"cannot compare: {error}")
        sys.exit(2)
