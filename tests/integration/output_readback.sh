#!/usr/bin/env bash
# The files of a run follow docs/output.md and open in the readers users have: runs decks/elastic_bar.toml
# for 20 steps on 2 ranks, then reads everything back with h5py (Debian's /usr/bin/python3) and
# checks
#   - output_*.h5: root attributes time (float64), step (int64), ranks (= 2), hvi_version (= hvi
#     --version); every /particles dataset docs/output.md lists, with its dtype and shape ([N] or [N,3]),
#     the extras the deck asks for (internal_energy [N], stress [N,6]), hvi's Polyvertex list
#     /particles/vertex (int64 [N], 0..N-1) and nothing else; ids unique
#     and exactly 0..N-1; finite values; both ranks own particles; the first output at t = 0,
#     step 0, the last at step 20;
#   - output.xdmf: well-formed XML, a Polyvertex grid per output file whose vertex list is
#     /particles/vertex, one Time per output file, in increasing order and equal to the
#     file's time attribute; every DataItem names an existing dataset with the declared dimensions
#     and a matching number type; every particle dataset is shown; every output_*.h5 is referenced;
#   - history.csv: the docs/output.md columns in order, then external_work, energy_error, mass and the
#     body's contact_force_<body>, velocity_<body>_x/y/z, then kinetic_/internal_energy_<body>, then
#     angular_momentum_x/y/z; steps increasing from 0 to 20; the last row's mass, momentum, angular
#     momentum and kinetic energy equal those summed from the last output file (same state, two
#     files).
# If ParaView's pvpython is installed, it opens output.xdmf headless and checks the number of time
# steps, points and vertex cells per step, the arrays and the id range; otherwise that check is
# reported as skipped.
# Without h5py the test is skipped (exit 0, with a message).
#
# Usage (tests/CMakeLists.txt): bash output_readback.sh HVI_EXE SOURCE_DIR WORK_DIR MPIEXEC
set -u
HVI=${1:?usage: output_readback.sh HVI_EXE SOURCE_DIR WORK_DIR MPIEXEC}
SRC=${2:?source dir}
WORK=${3:?work dir}
MPIEXEC=${4:?mpiexec}
PYTHON=/usr/bin/python3
STEPS=20
RANKS=2

if ! "$PYTHON" -c 'import h5py, numpy' 2>/dev/null; then
  echo "SKIPPED: $PYTHON cannot import h5py and numpy (Debian: apt-get install python3-h5py python3-numpy)"
  exit 0
fi

rm -rf "$WORK" && mkdir -p "$WORK" && cd "$WORK" || exit 1
OUT="$WORK/elastic_bar"
code=0
timeout 600 "$MPIEXEC" --oversubscribe -n $RANKS "$HVI" run "$SRC/decks/elastic_bar.toml" --max-steps $STEPS \
  --out "$OUT" >run.log 2>&1 || code=$?
if ((code != 0)); then
  cat run.log
  echo "FAIL: hvi run decks/elastic_bar.toml --max-steps $STEPS on $RANKS ranks exited with $code"
  exit 1
fi
version=$("$HVI" --version | sed -n 's/^hvi //p')

"$PYTHON" - "$OUT" "$STEPS" "$RANKS" "$version" <<'PYTHON' || exit 1
import csv
import glob
import math
import os
import sys
import xml.etree.ElementTree as ET

import h5py
import numpy as np

out, steps, ranks, version = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), sys.argv[4]
failures = []


def check(condition, message):
    if not condition:
        failures.append(message)
    return condition


# docs/output.md: the particle datasets, their dtypes and components; then the extras elastic_bar.toml asks for.
REQUIRED = {
    "id": ("uint64", 1), "position": ("float64", 3), "velocity": ("float64", 3), "mass": ("float64", 1),
    "density": ("float64", 1), "pressure": ("float64", 1), "von_mises": ("float64", 1),
    "plastic_strain": ("float64", 1), "damage": ("float64", 1), "temperature": ("float64", 1),
    "smoothing_length": ("float64", 1), "body": ("int32", 1), "material": ("int32", 1),
    "failed": ("uint8", 1), "rank": ("int32", 1),
}
OPTIONAL = {"fragment": ("int64", 1)}  # only when fragment detection ran
# hvi's addition: the Polyvertex vertex list of output.xdmf, each particle's row in its file.
TOPOLOGY = {"vertex": ("int64", 1)}
EXTRAS = {"internal_energy": ("float64", 1), "stress": ("float64", 6)}
HISTORY = ["time", "step", "dt", "kinetic_energy", "internal_energy", "contact_energy", "total_energy",
           "momentum_x", "momentum_y", "momentum_z"]
# elastic_bar has no walls (no wall_force_<i>) and one body, "bar": its contact force and velocity.
HISTORY_EXTRA = ["external_work", "energy_error", "mass", "contact_force_bar", "velocity_bar_x", "velocity_bar_y",
                 "velocity_bar_z", "kinetic_energy_bar", "internal_energy_bar", "angular_momentum_x",
                 "angular_momentum_y", "angular_momentum_z"]

files = sorted(os.path.basename(p) for p in glob.glob(os.path.join(out, "output_*.h5")))
check(files == ["output_000000.h5", "output_000001.h5"],
      f"expected output_000000.h5 and output_000001.h5 (start and end of a short run), found {files}")

# ---------------------------------------------------------------- HDF5 field outputs
times, n_points, last_state = {}, None, None
for name in files:
    with h5py.File(os.path.join(out, name), "r") as f:
        where = name
        attrs = f["/"].attrs
        for key, kind in (("time", np.floating), ("step", np.int64), ("ranks", np.integer)):
            check(key in attrs and np.ndim(attrs[key]) == 0 and np.issubdtype(np.asarray(attrs[key]).dtype, kind),
                  f"{where}: root attribute '{key}' missing or not a scalar {kind.__name__}")
        if "time" in attrs:
            check(np.asarray(attrs["time"]).dtype == np.float64, f"{where}: attribute time is not float64")
            times[name] = float(attrs["time"])
        check(int(attrs.get("ranks", -1)) == ranks, f"{where}: attribute ranks = {attrs.get('ranks')}, expected {ranks}")
        hv = attrs.get("hvi_version")
        hv = hv.decode() if isinstance(hv, bytes) else hv
        check(hv == version, f"{where}: attribute hvi_version = {hv!r}, expected {version!r} (hvi --version)")
        if not check("particles" in f, f"{where}: no /particles group"):
            continue
        group = f["particles"]
        expected = {**REQUIRED, **EXTRAS, **TOPOLOGY}
        for key in group:
            check(key in expected or key in OPTIONAL, f"{where}: unexpected dataset /particles/{key}")
        for key in expected:
            check(key in group, f"{where}: dataset /particles/{key} is missing")
        n = group["id"].shape[0] if "id" in group else 0
        check(n > 0, f"{where}: no particles")
        for key, (dtype, components) in {**expected, **OPTIONAL}.items():
            if key not in group:
                continue
            d = group[key]
            shape = (n,) if components == 1 else (n, components)
            check(d.dtype == np.dtype(dtype), f"{where}: /particles/{key} has dtype {d.dtype}, expected {dtype}")
            check(d.shape == shape, f"{where}: /particles/{key} has shape {d.shape}, expected {shape}")
            if d.dtype.kind == "f":
                check(np.all(np.isfinite(d[()])), f"{where}: /particles/{key} has non-finite values")
        if "id" in group:
            ids = group["id"][()]
            check(len(np.unique(ids)) == n, f"{where}: ids are not unique")
            check(np.array_equal(np.sort(ids), np.arange(n, dtype=np.uint64)), f"{where}: ids are not 0..N-1")
        if "vertex" in group:
            check(np.array_equal(group["vertex"][()], np.arange(n)), f"{where}: /particles/vertex is not 0..N-1 in row order")
        if "rank" in group:
            owners = set(np.unique(group["rank"][()]).tolist())
            check(owners == set(range(ranks)), f"{where}: particles owned by ranks {sorted(owners)}, expected 0..{ranks - 1}")
        if n_points is None:
            n_points = n
        check(n == n_points, f"{where}: {n} particles, the first output has {n_points}")
        step = int(attrs.get("step", -1))
        if name == files[0]:
            check(times.get(name) == 0.0 and step == 0, f"{where}: the first output is at t = {times.get(name)}, step {step}")
        if name == files[-1]:
            check(step == steps, f"{where}: the last output is at step {step}, expected {steps}")
            if all(k in group for k in ("mass", "velocity")):
                last_state = (group["mass"][()], group["velocity"][()], group["position"][()])

ordered = [times[f] for f in files if f in times]
check(all(a < b for a, b in zip(ordered, ordered[1:])), f"output times are not increasing: {ordered}")

# ---------------------------------------------------------------- output.xdmf
NUMBER_TYPES = {  # (NumberType, Precision) -> dtypes it may stand for (hvi declares uint64 as Int 8)
    ("Float", "8"): {"float64"}, ("Int", "8"): {"int64", "uint64"}, ("Int", "4"): {"int32"},
    ("UChar", "1"): {"uint8"},
}
ATTRIBUTE_TYPES = {"Scalar": 1, "Vector": 3, "Tensor6": 6}
xdmf_path = os.path.join(out, "output.xdmf")
try:
    root = ET.parse(xdmf_path).getroot()
except ET.ParseError as error:
    root = None
    check(False, f"output.xdmf is not well-formed XML: {error}")

if root is not None:
    check(root.tag == "Xdmf", f"output.xdmf: root element is <{root.tag}>, expected <Xdmf>")
    temporal = [g for g in root.iter("Grid") if g.get("CollectionType") == "Temporal"]
    if check(len(temporal) == 1, f"output.xdmf: {len(temporal)} temporal collections, expected 1"):
        step_grids = temporal[0].findall("Grid")
        check(len(step_grids) == len(files), f"output.xdmf: {len(step_grids)} steps for {len(files)} output files")
        referenced, xdmf_times = set(), []
        for i, step in enumerate(step_grids):
            where = f"output.xdmf step {i}"
            time_elements = step.findall("Time")
            if check(len(time_elements) == 1, f"{where}: {len(time_elements)} <Time> elements, expected 1"):
                xdmf_times.append(float(time_elements[0].get("Value")))
            uniform = [step] if step.get("GridType") == "Uniform" else step.findall("Grid")
            step_files = set()
            for grid in uniform:
                topology, geometry = grid.find("Topology"), grid.find("Geometry")
                if not check(topology is not None and geometry is not None, f"{where}: grid without Topology/Geometry"):
                    continue
                check(topology.get("TopologyType") == "Polyvertex", f"{where}: topology {topology.get('TopologyType')}")
                check(topology.get("NodesPerElement") == "1", f"{where}: Polyvertex with NodesPerElement {topology.get('NodesPerElement')}")
                points = int(topology.get("NumberOfElements", "-1"))
                check(points == n_points, f"{where}: Polyvertex of {points} points, expected {n_points}")
                items = [("topology", topology.find("DataItem"), 1), ("geometry", geometry.find("DataItem"), 3)]
                shown, in_file = set(), set()
                for attribute in grid.findall("Attribute"):
                    components = ATTRIBUTE_TYPES.get(attribute.get("AttributeType"))
                    check(components is not None, f"{where}: attribute {attribute.get('Name')} has type {attribute.get('AttributeType')}")
                    check(attribute.get("Center") == "Node", f"{where}: attribute {attribute.get('Name')} not node-centred")
                    items.append((attribute.get("Name"), attribute.find("DataItem"), components or 1))
                for label, item, components in items:
                    if not check(item is not None and item.get("Format") == "HDF", f"{where}: {label} has no HDF DataItem"):
                        continue
                    file_name, _, dataset = item.text.strip().partition(":")
                    step_files.add(file_name)
                    path = os.path.join(out, file_name)
                    if not check(os.path.isfile(path), f"{where}: {label} refers to missing file {file_name}"):
                        continue
                    with h5py.File(path, "r") as f:
                        if not check(dataset in f, f"{where}: {label} refers to missing dataset {file_name}:{dataset}"):
                            continue
                        d = f[dataset]
                        dims = tuple(int(x) for x in item.get("Dimensions").split())
                        check(dims == d.shape, f"{where}: {label} declares Dimensions {dims}, {dataset} has shape {d.shape}")
                        check(d.shape[1:] == (() if components == 1 else (components,)),
                              f"{where}: {label} has {components} components, {dataset} has shape {d.shape}")
                        number = (item.get("NumberType"), item.get("Precision"))
                        check(str(d.dtype) in NUMBER_TYPES.get(number, set()),
                              f"{where}: {label} declares {number}, {dataset} is {d.dtype}")
                        if label == "topology":
                            check(dataset == "/particles/vertex", f"{where}: the vertex list is {dataset}")
                        elif label == "geometry":
                            check(dataset == "/particles/position", f"{where}: geometry is {dataset}")
                            in_file = set(f["particles"].keys()) - {"position", "vertex"}
                        else:
                            check(dataset == f"/particles/{label}", f"{where}: attribute {label} shows {dataset}")
                            shown.add(label)
                check(in_file <= shown, f"{where}: datasets not shown in output.xdmf: {sorted(in_file - shown)}")
            if check(len(step_files) == 1, f"{where}: refers to files {sorted(step_files)}, expected one"):
                name = next(iter(step_files))
                referenced.add(name)
                if name in times and xdmf_times:
                    check(xdmf_times[-1] == times[name],
                          f"{where}: Time {xdmf_times[-1]!r} differs from the time attribute {times[name]!r} of {name}")
        check(referenced == set(files), f"output.xdmf references {sorted(referenced)}, the folder has {files}")
        check(all(a < b for a, b in zip(xdmf_times, xdmf_times[1:])), f"output.xdmf: times not increasing: {xdmf_times}")

# ---------------------------------------------------------------- history.csv
with open(os.path.join(out, "history.csv"), newline="") as f:
    rows = list(csv.reader(f))
header, body = rows[0], rows[1:]
check(header[:len(HISTORY)] == HISTORY, f"history.csv: the first columns are {header[:len(HISTORY)]}, expected {HISTORY}")
check(header == HISTORY + HISTORY_EXTRA, f"history.csv: columns {header}, expected {HISTORY + HISTORY_EXTRA}")
check(len(body) >= 2, f"history.csv: {len(body)} rows")
values = []
for number, row in enumerate(body, start=2):
    if not check(len(row) == len(header), f"history.csv line {number}: {len(row)} values for {len(header)} columns"):
        continue
    try:
        values.append([float(x) for x in row])
        check(row[1].isdigit(), f"history.csv line {number}: step '{row[1]}' is not an integer")
    except ValueError:
        check(False, f"history.csv line {number}: not numbers: {row}")
if values:
    table = np.array(values)
    column = {name: table[:, i] for i, name in enumerate(header)}
    check(np.all(np.isfinite(table)), "history.csv: non-finite values")
    check(np.all(np.diff(column["step"]) > 0), "history.csv: steps not strictly increasing")
    check(np.all(np.diff(column["time"]) > 0), "history.csv: times not strictly increasing")
    check(column["step"][0] == 0 and column["time"][0] == 0.0, "history.csv: the first row is not t = 0, step 0")
    check(column["step"][-1] == steps, f"history.csv: the last row is at step {column['step'][-1]:g}, expected {steps}")
    if last_state is not None:
        mass, velocity, position = last_state
        last = {name: column[name][-1] for name in header}

        def close(a, b):
            return math.isclose(a, b, rel_tol=1e-8, abs_tol=1e-12 * max(1.0, abs(b)))

        momentum = (mass[:, None] * velocity).sum(axis=0)
        kinetic = 0.5 * float((mass * (velocity ** 2).sum(axis=1)).sum())
        check(close(last["mass"], float(mass.sum())), f"history.csv mass {last['mass']} != sum of output masses {mass.sum()}")
        for c, axis in enumerate("xyz"):
            check(close(last[f"momentum_{axis}"], float(momentum[c])),
                  f"history.csv momentum_{axis} {last[f'momentum_{axis}']} != {momentum[c]} from {files[-1]}")
        angular = (mass[:, None] * np.cross(position, velocity)).sum(axis=0)
        scale = float(np.abs(mass[:, None] * position).sum() * np.abs(velocity).max())
        for c, axis in enumerate("xyz"):
            check(math.isclose(last[f"angular_momentum_{axis}"], float(angular[c]), rel_tol=1e-8, abs_tol=1e-12 * scale),
                  f"history.csv angular_momentum_{axis} {last[f'angular_momentum_{axis}']} != {angular[c]} from {files[-1]}")
        check(close(last["kinetic_energy"], kinetic),
              f"history.csv kinetic_energy {last['kinetic_energy']} != {kinetic} from {files[-1]}")

for message in failures:
    print("FAIL:", message)
print(f"output_readback: {len(files)} output files, {n_points} particles, {len(failures)} failures")
sys.exit(1 if failures else 0)
PYTHON

# ---------------------------------------------------------------- ParaView, when installed
if ! command -v pvpython >/dev/null 2>&1; then
  echo "SKIPPED: ParaView check (pvpython is not installed)"
  exit 0
fi
cat >paraview_check.py <<'PYTHON'
import sys
from paraview.simple import OpenDataFile

path, outputs, points = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
reader = OpenDataFile(path)
if reader is None:
    sys.exit(f"FAIL: ParaView cannot open {path}")
times = list(reader.TimestepValues)
failures = []
if len(times) != outputs:
    failures.append(f"ParaView sees {len(times)} time steps {times}, expected {outputs}")
for t in times:
    reader.UpdatePipeline(t)
    info = reader.GetDataInformation()
    if info.GetNumberOfPoints() != points:
        failures.append(f"t = {t}: ParaView reads {info.GetNumberOfPoints()} points, expected {points}")
    # One vertex cell per particle, or only the Point Gaussian representation shows anything.
    if info.GetNumberOfCells() != points:
        failures.append(f"t = {t}: ParaView builds {info.GetNumberOfCells()} cells, expected {points} vertices")
    arrays = set(reader.PointData.keys())
    for name in ("id", "velocity", "pressure", "density", "rank", "stress"):
        if name not in arrays:
            failures.append(f"t = {t}: ParaView has no point array '{name}' (has {sorted(arrays)})")
    if "id" in arrays:
        lo, hi = reader.PointData["id"].GetRange()
        if (lo, hi) != (0, points - 1):
            failures.append(f"t = {t}: ParaView reads ids in [{lo}, {hi}], expected [0, {points - 1}]")
for message in failures:
    print("FAIL:", message)
print(f"paraview: {reader.GetXMLName()} read {len(times)} time steps, {len(failures)} failures")
sys.exit(1 if failures else 0)
PYTHON
points=$("$PYTHON" -c 'import h5py, sys; print(h5py.File(sys.argv[1], "r")["particles/id"].shape[0])' "$OUT/output_000000.h5")
if command -v xvfb-run >/dev/null 2>&1; then
  pv=(xvfb-run -a pvpython)
else
  pv=(pvpython --force-offscreen-rendering)
fi
code=0
# ParaView's XDMF readers resolve the HDF5 files against the XDMF file's folder: give a full path.
timeout 300 "${pv[@]}" paraview_check.py "$OUT/output.xdmf" 2 "$points" >paraview.log 2>&1 || code=$?
grep -E '^(FAIL|paraview):' paraview.log
if ((code != 0)); then
  echo "FAIL: the ParaView check exited with $code; its output:"
  tail -n 40 paraview.log
  exit 1
fi
