#!/usr/bin/env bash
# scripts/render.py (pvpython): the pictures of a run, read back pixel by pixel against the run's
# own HDF5 output. Two short runs of tests/data/decks/perforation_fem.toml at 600 m/s on 2 ranks:
# the FE plate at 8 us (744 of its elements eroded around the plug) and the hybrid plate (SPH
# core tied to an FE ring) at 6 us. Checked:
#   1. FE, a section (--view y --clip y --flat, plastic_strain on 0-1): the eroded elements are left
#      out (render.py's count = the output's elements with eroded != 0), and at the projected
#      centroid of each active element the plane y = centre cuts, where the picture is uniform over
#      5 x 5 pixels, the colour read back through the viridis map gives that element's plastic
#      strain within 0.01 (95 % of the points; a cut element can hide behind a neighbour the same
#      plane cuts). Measured: all 542 cut elements readable, median error 0. --show-eroded draws
#      every element.
#   2. Hybrid, the same section coloured by velocity z: the particles drawn are those behind the
#      plane (y below the centre), and at the centre of each particle of the row nearest the plane
#      the colour gives its velocity within 1 % of the colour range (95 % of them).
#   3. Hybrid, seen whole along z: the picture's silhouette (its non-white pixels near the model) is
#      the model's projected bounding box (the particles drawn as discs of radius 0.4 h) to 2
#      pixels on each side, on the scale render.py prints.
#   4. --bodies 0 draws the projectile's elements alone. Without a display (DISPLAY unset, as a user on a cluster node), render.py starts an Xvfb of its
#      own and writes the picture of the asked size.
#   5. Bad input exits 2 with a message: no such output, an unknown field (the message lists the
#      output's fields), a step out of range, a bad --size or --view.
# About 60 s (two runs of 10 s, five pictures of 3-5 s). Needs ParaView's Python modules and
# xvfb-run (scripts/install-deps.sh installs python3-paraview and xvfb).
# Usage (tests/CMakeLists.txt): bash render.sh HVI_EXE SOURCE_DIR WORK_DIR MPIEXEC
# processors: 2
set -u
HVI=${1:?usage: render.sh HVI_EXE SOURCE_DIR WORK_DIR MPIEXEC}
SRC=${2:?source dir}
WORK=${3:?work dir}
MPIEXEC=${4:?mpiexec}
PYTHON=/usr/bin/python3
rm -rf "$WORK" && mkdir -p "$WORK" && cd "$WORK" || exit 1
if ! /usr/bin/python3 -c "import paraview.simple" 2>/dev/null; then
  echo "FAIL: ParaView's Python modules are not installed (scripts/install-deps.sh installs python3-paraview)"
  exit 1
fi
if ! command -v xvfb-run >/dev/null 2>&1; then
  echo "FAIL: xvfb-run is not installed (scripts/install-deps.sh installs xvfb)"
  exit 1
fi

HYBRID='/^name = "plate"/,/^shape/ { /^method = "fem"/d; s/^shape = .*/shape = { kind = "hybrid_plate", size = [16e-3, 16e-3], thickness = 2e-3, core_radius = 4e-3, center = [0, 0, -1e-3] }/ }; s/radius = 9e-3, inner_radius/radius = 12e-3, inner_radius/'
cp -r "$SRC/tests/data/decks/materials" .
sed -e 's/SPEED/600/; s/END/8e-6/' "$SRC/tests/data/decks/perforation_fem.toml" >fe.toml
sed -e 's/SPEED/600/; s/END/6e-6/' "$SRC/tests/data/decks/perforation_fem.toml" | sed "$HYBRID" >hybrid.toml
for name in fe hybrid; do
  if ! "$MPIEXEC" -n 2 "$HVI" run $name.toml --out $name >$name.log 2>&1; then
    echo "FAIL: hvi run $name.toml"; tail -n 20 $name.log; exit 1
  fi
done

# All pictures under one X server, started once.
cat >pictures.sh <<SHELL
render() { name=\$1; shift; "$SRC/scripts/render.py" "\$@" >\$name.out 2>\$name.err; echo \$? >\$name.code; }
render fe_section fe --view y --clip y --flat --field plastic_strain --range 0,1 --size 1000,800 --out fe_section.png
render fe_eroded fe --view y --flat --show-eroded --size 400,300 --out fe_eroded.png
render hybrid_section hybrid --view y --clip y --flat --field velocity --component z --size 1200,800 --zoom 1.5 --out hybrid_section.png
render hybrid_whole hybrid --view z --flat --field pressure --size 900,900 --out hybrid_whole.png
render hybrid_projectile hybrid --bodies 0 --view z --size 300,300 --out hybrid_projectile.png
render no_output missing_folder --out x.png
render bad_field fe --field plastic_stran --out x.png
render bad_step fe --step 7 --out x.png
render bad_size fe --size 100 --out x.png
render bad_view fe --view sideways --out x.png
SHELL
# -noreset: Xvfb otherwise resets when its last client leaves, and a picture started during the
# reset finds no display.
timeout 600 xvfb-run -a -s "-screen 0 1600x1200x24 -noreset" bash pictures.sh
# Without a display, as a user runs it: render.py starts an Xvfb of its own.
(unset DISPLAY; "$SRC/scripts/render.py" fe --view iso --size 320,240 --out own_display.png >own_display.out 2>own_display.err
 echo $? >own_display.code)
for name in fe_section fe_eroded hybrid_section hybrid_whole hybrid_projectile own_display; do
  if [[ $(cat $name.code 2>/dev/null) != 0 ]]; then
    echo "FAIL: render.py $name exited with $(cat $name.code 2>/dev/null)"; tail -n 20 $name.err; exit 1
  fi
  cat $name.out
done

"$PYTHON" - "$SRC" <<'PYTHON'
import glob, math, re, sys
import h5py
import numpy as np
from PIL import Image
from matplotlib import colormaps

failures = []
def check(ok, message):
    if not ok:
        failures.append(message)

viridis = colormaps["viridis"](np.linspace(0, 1, 1024))[:, :3] * 255

def read(name):
    """render.py's report: its text, the picture's centre and metres per pixel, the clip plane."""
    text = open(f"{name}.out").read()
    scale = re.search(r"scale: centre (\S+) (\S+) (\S+), height (\S+) m over (\d+) pixels", text)
    clip = re.search(r"clip: kept y < (\S+) m", text)
    if "--clip" in open("pictures.sh").read().split(f"render {name} ")[1].split("\n")[0] and not clip:
        sys.exit(f"FAIL: {name}: render.py does not report keeping y < the centre plane:\n{text}")
    return (text, np.array([float(v) for v in scale.groups()[:3]]), float(scale.group(4)) / int(scale.group(5)),
            float(clip.group(1)) if clip else None)

def picture(name):
    return np.asarray(Image.open(f"{name}.png").convert("RGB")).astype(float)

def value_at(image, col, row, low, high):
    """The colour-map value of the pixel, or None where the 5 x 5 pixels around it differ."""
    r, c = int(round(row)), int(round(col))
    if not (2 <= r < image.shape[0] - 2 and 2 <= c < image.shape[1] - 2):
        return None
    patch = image[r - 2:r + 3, c - 2:c + 3].reshape(-1, 3)
    if np.abs(patch - patch[12]).max() > 2:
        return None
    k = np.argmin(((viridis - patch[12]) ** 2).sum(axis=1))
    if ((viridis[k] - patch[12]) ** 2).sum() > 48:  # not a colour of the map (white, an edge)
        return None
    return low + (high - low) * k / (len(viridis) - 1)

def pixel(image, centre, metres_per_pixel, right, up, point):
    """Where a point lands in a parallel view (right and up: the screen's axes in the model)."""
    d = np.asarray(point) - centre
    return (image.shape[1] / 2 + d @ right / metres_per_pixel - 0.5,
            image.shape[0] / 2 - d @ up / metres_per_pixel - 0.5)

def last(folder):
    return h5py.File(sorted(glob.glob(f"{folder}/output_*.h5"))[-1], "r")

# The camera of --view y sits at +y with z up: the screen's right is -x.
right_y, up_y = np.array([-1.0, 0, 0]), np.array([0, 0, 1.0])

# ---- 1. FE section, eroded elements left out
text, centre, mpp, plane = read("fe_section")
image = picture("fe_section")
with last("fe") as f:
    nodes = f["mesh/node_position"][:]
    connectivity = f["mesh/connectivity"][:]
    eroded = f["mesh/eroded"][:] != 0
    strain = f["mesh/element_plastic_strain"][:]
hidden = int(re.search(r"mesh: (\d+) elements drawn, (\d+) eroded hidden", text).group(2))
check(hidden == eroded.sum() > 0, f"render.py hid {hidden} eroded elements, the output has {eroded.sum()}")
y = nodes[connectivity][:, :, 1]
cut = (~eroded) & (y.min(axis=1) < plane) & (y.max(axis=1) > plane)
centroids = nodes[connectivity].mean(axis=1)
errors = []
for e in np.flatnonzero(cut):
    col, row = pixel(image, centre, mpp, right_y, up_y, centroids[e])
    seen = value_at(image, col, row, 0.0, 1.0)
    if seen is not None:
        errors.append(abs(seen - min(strain[e], 1.0)))
errors = np.array(errors)
check(len(errors) >= 0.5 * cut.sum(), f"FE section: only {len(errors)} of the {cut.sum()} cut elements are readable in the picture")
good = (errors < 0.01).mean() if len(errors) else 0
check(good >= 0.95, f"FE section: {good:.1%} of {len(errors)} elements read back within 0.01 of their plastic strain (median error {np.median(errors) if len(errors) else math.nan:.3f})")
print(f"FE section: {cut.sum()} elements cut by the plane, {len(errors)} readable, {good:.1%} within 0.01 "
      f"(median error {np.median(errors):.4f}, largest {errors.max():.4f}); {hidden} eroded hidden")
text = open("fe_eroded.out").read()
drawn, hidden = (int(v) for v in re.search(r"mesh: (\d+) elements drawn, (\d+) eroded hidden", text).groups())
check((drawn, hidden) == (len(eroded), 0), f"--show-eroded drew {drawn} elements and hid {hidden}, expected {len(eroded)} and 0")

# ---- 2. hybrid section, particles coloured by velocity z
text, centre, mpp, plane = read("hybrid_section")
image = picture("hybrid_section")
low, high = (float(v) for v in re.search(r"colour range (\S+) to (\S+)", text).groups())
with last("hybrid") as f:
    position = f["particles/position"][:]
    velocity = f["particles/velocity"][:, 2]
    h = f["particles/smoothing_length"][:]
drawn = int(re.search(r"particles: (\d+) drawn", text).group(1))
behind = position[:, 1] < plane
check(behind.sum() <= drawn <= (position[:, 1] <= plane).sum(),
      f"hybrid section: {drawn} particles drawn, {behind.sum()} lie behind the plane")
front_row = behind & (position[:, 1] > position[behind, 1].max() - 0.25 * np.median(h))
errors = []
for p in np.flatnonzero(front_row):
    col, row = pixel(image, centre, mpp, right_y, up_y, position[p])
    seen = value_at(image, col, row, low, high)
    if seen is not None:
        errors.append(abs(seen - velocity[p]) / (high - low))
errors = np.array(errors)
good = (errors < 0.01).mean() if len(errors) else 0
check(len(errors) >= 0.5 * front_row.sum() and good >= 0.95,
      f"hybrid section: {len(errors)} of {front_row.sum()} front particles readable, {good:.1%} within 1 % of the range")
print(f"hybrid section: {drawn} particles drawn, {front_row.sum()} in the front row, {len(errors)} readable, "
      f"{good:.1%} within 1 % of the velocity range (median {np.median(errors):.4f}, largest {errors.max():.4f})")

# ---- 3. hybrid seen whole along z: the silhouette is the model's bounding box
text, centre, mpp, _ = read("hybrid_whole")
image = picture("hybrid_whole")
with last("hybrid") as f:
    nodes = f["mesh/node_position"][:]
    particles = f["particles/position"][:]
    radius = 0.4 * f["particles/smoothing_length"][:]
# --view z: the camera at +z with y up, the screen's right is +x. The particles' discs reach 0.4 h
# beyond their centres.
lo = np.minimum(nodes.min(axis=0), (particles - radius[:, None]).min(axis=0))
hi = np.maximum(nodes.max(axis=0), (particles + radius[:, None]).max(axis=0))
col_lo, row_hi = pixel(image, centre, mpp, np.array([1.0, 0, 0]), np.array([0, 1.0, 0]), lo)
col_hi, row_lo = pixel(image, centre, mpp, np.array([1.0, 0, 0]), np.array([0, 1.0, 0]), hi)
margin = 20
window = image[int(row_lo) - margin:int(row_hi) + margin, int(col_lo) - margin:int(col_hi) + margin]
rows, cols = np.nonzero((window < 250).any(axis=2))
found = (cols.min() + int(col_lo) - margin, cols.max() + int(col_lo) - margin,
         rows.min() + int(row_lo) - margin, rows.max() + int(row_lo) - margin)
expected = (col_lo, col_hi, row_lo, row_hi)
for side, f_, e_ in zip(("left", "right", "top", "bottom"), found, expected):
    check(abs(f_ - e_) <= 2, f"hybrid whole: the silhouette's {side} edge is at pixel {f_}, the model's at {e_:.1f}")
# --bodies 0: the projectile's elements alone, no particle of the plate's core.
text = open("hybrid_projectile.out").read()
with last("hybrid") as f:
    projectile = int((f["mesh/element_body"][:] == 0).sum())
drawn = int(re.search(r"mesh: (\d+) elements drawn", text).group(1))
particles = re.search(r"particles: (\d+) drawn", text)
check(drawn == projectile > 0 and particles and int(particles.group(1)) == 0,
      f"--bodies 0 drew {drawn} elements and {particles.group(1) if particles else '?'} particles, expected {projectile} and 0")
size = Image.open("own_display.png").size
check(size == (320, 240), f"render.py without a display wrote a picture of {size} pixels, expected (320, 240)")
print(f"hybrid whole: silhouette {found}, the model's box {tuple(round(v, 1) for v in expected)}")

for message in failures:
    print("FAIL:", message)
sys.exit(1 if failures else 0)
PYTHON
code=$?

# ---- 5. bad input
expect_bad() {  # name pattern
  local got
  got=$(cat $1.code)
  if [[ $got != 2 ]] || ! grep -q -- "$2" $1.err; then
    echo "FAIL: render.py $1 exited with $got (expected 2 and a message matching '$2'):"; cat $1.err; code=1
  fi
}
expect_bad no_output "missing_folder: no output.xdmf there"
expect_bad bad_field "'plastic_stran' is not in .*(it has: .*plastic_strain"
expect_bad bad_step "the run has outputs 0-1"
expect_bad bad_size "expected two comma-separated numbers"
expect_bad bad_view "expected one of x, -x, y, -y, z, -z, iso or a direction X,Y,Z, got 'sideways'"
((code == 0)) && echo "render: all checks passed"
exit $code
