#!/usr/bin/env bash
# The FE time loop end to end: decks/sedov_hex.toml (27 000 hexahedra, 2 ranks, a few seconds) and
# its files, read back with h5py (Debian's /usr/bin/python3):
#   - Sedov-Taylor: the shock radius at the final time (the outer half-maximum of the shell-averaged
#     density, a shell per element edge) within 5 % of r = xi0 (E t^2 / rho)^(1/5) with xi0 = 1.033
#     for gamma = 1.4 (Sedov's alpha = 0.851; 1.15 is the constant of gamma = 5/3), growing as
#     t^0.4 within 10 % (fitted over the outputs; 0.375 measured: the smeared early front leads);
#     the relative energy error of history.csv below 2 %; the hourglass energy is printed as a share of the
#     internal energy and must stay below 5 % (3.4 % measured with the deck's stiffness control; the
#     viscous form takes 18 % of this one-element start, see docs/deck.md);
#   - /mesh of every output_*.h5 as docs/output.md lists it (names, dtypes, shapes; the stress tensor's
#     trace is -3 p and its von Mises the element's, the displacement 0 at step 0), node and element ids
#     exactly 0..M-1 and 0..E-1, connectivity rows inside the file's node rows, both ranks own
#     elements; output.xdmf has a Hexahedron grid per step whose DataItems name existing datasets
#     with the declared dimensions;
#   - a mixed deck (an SPH sphere and an FE cylinder, 5 steps) writes both grids as a spatial
#     collection per step;
#   - with pvpython: ParaView opens both output.xdmf files and reads the points, cells and arrays.
# Without h5py the test is skipped (exit 0, with a message).
#
# Usage (tests/CMakeLists.txt): bash sedov_hex.sh HVI_EXE SOURCE_DIR WORK_DIR MPIEXEC
set -u
HVI=${1:?usage: sedov_hex.sh HVI_EXE SOURCE_DIR WORK_DIR MPIEXEC}
SRC=${2:?source dir}
WORK=${3:?work dir}
MPIEXEC=${4:?mpiexec}
PYTHON=/usr/bin/python3

if ! "$PYTHON" -c 'import h5py, numpy' 2>/dev/null; then
  echo "SKIPPED: $PYTHON cannot import h5py and numpy (Debian: apt-get install python3-h5py python3-numpy)"
  exit 0
fi
rm -rf "$WORK" && mkdir -p "$WORK" && cd "$WORK" || exit 1

run() {  # run NAME DECK [args...]
  local name=$1 deck=$2
  shift 2
  local code=0
  timeout 900 "$MPIEXEC" --oversubscribe -n 2 "$HVI" run "$deck" --out "$WORK/$name" "$@" >"$name.log" 2>&1 || code=$?
  if ((code != 0)); then
    cat "$name.log"
    echo "FAIL: hvi run $deck $* on 2 ranks exited with $code"
    exit 1
  fi
}

run sedov "$SRC/decks/sedov_hex.toml"
cat >mixed.toml <<'DECK'
[run]
end_time = 1.0
[[material]]
name = "copper"
include = "materials/copper_linear_hardening.toml"
[[body]]
name = "blob"
material = "copper"
spacing = 1e-3
shape = { kind = "sphere", radius = 3e-3, center = [0, 0, 15e-3] }
velocity = [0, 0, -300]
[[body]]
name = "bar"
material = "copper"
method = "fem"
spacing = 1e-3
shape = { kind = "cylinder", radius = 3e-3, length = 10e-3, base = [0, 0, 0], axis = [0, 0, 1] }
velocity = [0, 0, 300]
DECK
run mixed mixed.toml --max-steps 5

"$PYTHON" - "$WORK/sedov" "$WORK/mixed" <<'PYTHON' || exit 1
import csv, glob, math, os, sys
import xml.etree.ElementTree as ET
import h5py
import numpy as np

sedov, mixed = sys.argv[1], sys.argv[2]
failures = []
def check(ok, message):
    if not ok:
        failures.append(message)

MESH = {  # docs/output.md /mesh datasets: dtype, components (0: rank-1)
    "node_id": ("uint64", 0), "node_position": ("float64", 3), "node_velocity": ("float64", 3),
    "node_mass": ("float64", 0), "node_displacement": ("float64", 3), "element_stress": ("float64", 6),
    "element_id": ("uint64", 0), "connectivity": ("int64", 8),
    "element_mass": ("float64", 0), "element_density": ("float64", 0), "element_pressure": ("float64", 0),
    "element_von_mises": ("float64", 0), "element_plastic_strain": ("float64", 0),
    "element_damage": ("float64", 0), "element_temperature": ("float64", 0),
    "element_internal_energy": ("float64", 0), "element_body": ("int32", 0),
    "element_material": ("int32", 0), "eroded": ("uint8", 0), "element_rank": ("int32", 0)}

def check_mesh_file(path):
    with h5py.File(path, "r") as f:
        check("mesh" in f, f"{path}: no /mesh group")
        if "mesh" not in f:
            return
        g = f["mesh"]
        check(sorted(g.keys()) == sorted(MESH), f"{path}: /mesh holds {sorted(g.keys())}")
        M, E = g["node_id"].shape[0], g["element_id"].shape[0]
        for name, (dtype, comps) in MESH.items():
            if name not in g:
                continue
            d = g[name]
            rows = M if name.startswith("node_") else E
            shape = (rows,) if comps == 0 else (rows, comps)
            check(d.dtype == np.dtype(dtype), f"{path}: /mesh/{name} is {d.dtype}, want {dtype}")
            check(d.shape == shape, f"{path}: /mesh/{name} has shape {d.shape}, want {shape}")
            if d.dtype.kind == "f":
                check(np.all(np.isfinite(d[:])), f"{path}: /mesh/{name} has non-finite values")
        check(np.array_equal(np.sort(g["node_id"][:]), np.arange(M)), f"{path}: node ids are not 0..M-1")
        check(np.array_equal(np.sort(g["element_id"][:]), np.arange(E)), f"{path}: element ids are not 0..E-1")
        c = g["connectivity"][:]
        check(c.min() >= 0 and c.max() < M, f"{path}: connectivity outside the node rows")
        check(set(np.unique(g["element_rank"][:])) == {0, 1}, f"{path}: not both ranks own elements")
        check(f.attrs["ranks"] == 2, f"{path}: ranks attribute {f.attrs['ranks']}")
        # The stress tensor (xx yy zz xy yz xz) against the element's own pressure and von Mises.
        sigma, p = g["element_stress"][:], g["element_pressure"][:]
        scale = max(1.0, np.abs(p).max())
        check(np.allclose(-sigma[:, :3].mean(axis=1), p, rtol=0, atol=1e-12 * scale), f"{path}: stress trace is not -3 p")
        dev = sigma.copy()
        dev[:, :3] += p[:, None]
        vm = np.sqrt(1.5 * ((dev[:, :3] ** 2).sum(axis=1) + 2 * (dev[:, 3:] ** 2).sum(axis=1)))
        check(np.allclose(vm, g["element_von_mises"][:], rtol=1e-9, atol=1e-12 * scale),
              f"{path}: von Mises of the stress tensor differs from element_von_mises")
        # The displacement is x - x0: zero in the first output.
        if f.attrs["step"] == 0:
            check(np.all(g["node_displacement"][:] == 0), f"{path}: nonzero displacement at step 0")

def check_xdmf(folder, grids_per_step):
    tree = ET.parse(os.path.join(folder, "output.xdmf"))
    steps = 0
    for item in tree.iter("DataItem"):
        text = item.text.strip()
        name, dataset = text.split(":")
        dims = tuple(int(x) for x in item.get("Dimensions").split())
        with h5py.File(os.path.join(folder, name), "r") as f:
            check(dataset in f, f"xdmf names {text}, which does not exist")
            if dataset in f:
                shape = f[dataset].shape
                check(shape == dims or (len(dims) == 1 and shape == (dims[0],)),
                      f"xdmf declares {text} as {dims}, the file has {shape}")
    hexes = [t for t in tree.iter("Topology") if t.get("TopologyType") == "Hexahedron"]
    files = sorted(glob.glob(os.path.join(folder, "output_*.h5")))
    check(len(hexes) == len(files), f"{folder}: {len(hexes)} Hexahedron grids for {len(files)} output files")
    spatial = [g for g in tree.iter("Grid") if g.get("CollectionType") == "Spatial"]
    if grids_per_step > 1:
        check(len(spatial) == len(files), f"{folder}: {len(spatial)} spatial collections for {len(files)} files")
        for s in spatial:
            check(len(s.findall("Grid")) == grids_per_step, f"{folder}: a step has {len(s.findall('Grid'))} grids")

for path in sorted(glob.glob(os.path.join(sedov, "output_*.h5"))) + sorted(glob.glob(os.path.join(mixed, "output_*.h5"))):
    check_mesh_file(path)
check_xdmf(sedov, 1)
check_xdmf(mixed, 2)
with h5py.File(sorted(glob.glob(os.path.join(mixed, "output_*.h5")))[-1], "r") as f:
    check("particles" in f and "mesh" in f, "the mixed run's output lacks /particles or /mesh")

# Sedov-Taylor
def shock(path):
    """Time, shock radius (outer half maximum of the shell-averaged density), peak density and its radius."""
    with h5py.File(path, "r") as f:
        t = f.attrs["time"]
        x = f["mesh/node_position"][:]
        c = f["mesh/connectivity"][:]
        rho = f["mesh/element_density"][:]
        h = np.cbrt(np.mean(f["mesh/element_mass"][:]) / 1.0)
    r = np.linalg.norm(x[c].mean(axis=1), axis=1)
    shell = (r / h).astype(int)
    profile = np.array([rho[shell == k].mean() if np.any(shell == k) else 1.0 for k in range(shell.max() + 1)])
    peak = int(np.argmax(profile))
    half = 0.5 * (1.0 + profile[peak])
    k = peak
    while k + 1 < len(profile) and profile[k + 1] > half:
        k += 1
    # Linear interpolation between the shell centres around the half maximum.
    front = (k + 0.5) * h + (profile[k] - half) / (profile[k] - profile[k + 1]) * h
    return t, front, profile[peak], (peak + 0.5) * h

outputs = sorted(glob.glob(os.path.join(sedov, "output_*.h5")))
fronts = [shock(p) for p in outputs[1:]]
t, front, peak_density, peak_radius = fronts[-1]
# r ~ t^(2/5): the exponent fitted over the outputs after t = 0.
exponent = np.polyfit(np.log([f[0] for f in fronts]), np.log([f[1] for f in fronts]), 1)[0]
E, density, xi0 = 8 * 0.125, 1.0, 1.033
analytic = xi0 * (E * t * t / density) ** 0.2
error = front / analytic - 1
with open(os.path.join(sedov, "history.csv")) as f:
    rows = list(csv.DictReader(f))
final = rows[-1]
energy_error = float(final["energy_error"])
share = float(final["hourglass_energy"]) / float(final["internal_energy"])
print(f"sedov: t = {t:.3f} s, shock at {front:.4f} m (density peak {peak_density:.2f} at {peak_radius:.4f} m), "
      f"analytic {analytic:.4f} m: {100 * error:+.2f} %; r ~ t^{exponent:.3f} (0.4); energy error "
      f"{100 * energy_error:+.3f} %; hourglass energy {100 * share:.1f} % of the internal energy; {final['step']} steps")
check(abs(error) < 0.05, f"shock radius {front:.4f} is {100 * error:+.2f} % off the analytic {analytic:.4f}")
check(abs(energy_error) < 0.02, f"energy error {energy_error:.4f}")
check(abs(exponent / 0.4 - 1) < 0.1, f"shock radius grows as t^{exponent:.3f}, not t^0.4")
check(0 < share < 0.05, f"hourglass energy {100 * share:.1f} % of the internal energy")
for m in failures:
    print("FAIL:", m)
sys.exit(1 if failures else 0)
PYTHON

if ! command -v pvpython >/dev/null 2>&1; then
  echo "SKIPPED: ParaView check (pvpython is not installed)"
  exit 0
fi
cat >paraview_check.py <<'PYTHON'
import sys
from paraview.simple import OpenDataFile
import h5py
failures = []
for path, h5 in ((sys.argv[1], sys.argv[2]), (sys.argv[3], sys.argv[4])):
    with h5py.File(h5, "r") as f:
        points = f["mesh/node_id"].shape[0] + (f["particles/id"].shape[0] if "particles" in f else 0)
        cells = f["mesh/element_id"].shape[0] + (f["particles/id"].shape[0] if "particles" in f else 0)
    reader = OpenDataFile(path)
    if reader is None:
        sys.exit(f"FAIL: ParaView cannot open {path}")
    times = list(reader.TimestepValues)
    reader.UpdatePipeline(times[-1])
    info = reader.GetDataInformation()
    if info.GetNumberOfPoints() != points or info.GetNumberOfCells() != cells:
        failures.append(f"{path}: ParaView reads {info.GetNumberOfPoints()} points / {info.GetNumberOfCells()} "
                        f"cells, expected {points} / {cells}")
    arrays = set(reader.CellData.keys())
    for name in ("density", "pressure", "rank"):
        if name not in arrays:
            failures.append(f"{path}: no cell array '{name}' (has {sorted(arrays)})")
    print(f"paraview: {path}: {len(times)} time steps, {info.GetNumberOfPoints()} points, "
          f"{info.GetNumberOfCells()} cells")
for message in failures:
    print("FAIL:", message)
sys.exit(1 if failures else 0)
PYTHON
if command -v xvfb-run >/dev/null 2>&1; then
  pv=(xvfb-run -a pvpython)
else
  pv=(pvpython --force-offscreen-rendering)
fi
last_sedov=$(ls "$WORK"/sedov/output_*.h5 | tail -n 1)
last_mixed=$(ls "$WORK"/mixed/output_*.h5 | tail -n 1)
code=0
timeout 300 "${pv[@]}" paraview_check.py "$WORK/sedov/output.xdmf" "$last_sedov" "$WORK/mixed/output.xdmf" \
  "$last_mixed" >paraview.log 2>&1 || code=$?
grep -E '^(FAIL|paraview):' paraview.log
if ((code != 0)); then
  echo "FAIL: the ParaView check exited with $code; its output:"
  tail -n 40 paraview.log
  exit 1
fi
