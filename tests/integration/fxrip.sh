#!/usr/bin/env bash
# FXRIP (scripts/fxrip, thesis 5.5) against synthetic radiographs of known motion
# (scripts/fxrip/synthetic.py, fixed seeds): 6 frames of 720x480 px, 16-bit, Poisson and Gaussian
# noise, every frame but the first seen through its own affine distortion of about 1 %.
#   1. The unit checks (scripts/fxrip/tests) pass.
#   2. An irregular polygon (seed 1, read from its sequence.json) and a cylinder silhouette (seed 2,
#      given by --images/--times/--scale and a --refs-file of marker clicks up to 3 px off, snapped
#      by --refine-refs) are tracked with PMA, NR and NR+. For every pair the velocity must be
#      within 2 % of the truth (450, 120) m/s and the rotation within 1 degree of the truth (8.6 to
#      10.0 degrees per pair). Measured: velocity errors at most 0.39 % (polygon) and 0.55 %
#      (cylinder); rotation errors, mean (max), PMA 0.25 (0.43), NR 0.16 (0.25), NR+ 0.16 (0.25)
#      degrees on the polygon, 0.17 (0.26), 0.13 (0.32), 0.13 (0.32) on the cylinder.
#   3. `align` recovers a frame's known distortion: the matrix within 1e-3 of the inverse
#      (measured 1.5e-4), the markers within 0.1 px of the reference frame's (0.07 px), and the
#      fragment's dark centroid in the aligned image within 0.3 px of its true position (0.10 px).
#   4. `alignment-error` (the study of Fig. 5.13, 40 picks within 5 px per marker, 64,000
#      combinations) against the actual error of aligning a distorted frame onto the reference
#      frame from the same picked markers, measured against the known perfect alignment: mean, std
#      and max at every grid point within 3 % (measured 0.4, 0.8, 2.0 %). They differ only to second
#      order, by the frame's distortion (about 1 %) and the mismatch map's own stretch (5 px over a
#      triangle of some 400 px, about 1 %), which the estimate cannot know. For 4000 other picks the
#      mean error inside the reference triangle and outside it within 5 % of the estimate's
#      (measured 2.32 against 2.35 px, 3.15 against 3.13 px).
#   5. Bad input (a missing or non-PNG image or sequence file, a bad --scale or --pick, the wrong
#      number of --refs, times that do not increase, a pick far from any outline, collinear
#      reference points, an unknown method) exits 2 with a message naming the file or option.
# About 20 s on one core.
# Without OpenCV for /usr/bin/python3 the test is skipped (exit 0, with a message).
#
# Usage (tests/CMakeLists.txt): bash fxrip.sh HVI_EXE SOURCE_DIR WORK_DIR MPIEXEC
# processors: 1
set -u
SRC=${2:?usage: fxrip.sh HVI_EXE SOURCE_DIR WORK_DIR MPIEXEC}
WORK=${3:?work dir}
PYTHON=/usr/bin/python3
export PYTHONDONTWRITEBYTECODE=1  # no __pycache__ in the source tree
# shellcheck source=../support/integration.sh
source "$SRC/tests/support/integration.sh"

if ! "$PYTHON" -c 'import cv2, numpy' 2>/dev/null; then
  echo "SKIPPED: $PYTHON cannot import cv2 and numpy (Debian: apt-get install python3-opencv python3-numpy)"
  exit 0
fi
rm -rf "$WORK" && mkdir -p "$WORK" && cd "$WORK" || exit 1
FXRIP=("$PYTHON" "$SRC/scripts/fxrip/fxrip.py")
export FXRIP_SRC=$SRC

# 1. unit checks
if ! (cd "$SRC/scripts" && "$PYTHON" -m unittest discover -s fxrip/tests -t . -q) >unit.log 2>&1; then
  cat unit.log
  fail "the unit checks of scripts/fxrip/tests"
fi

# 2. tracking
"$PYTHON" "$SRC/scripts/fxrip/synthetic.py" --out polygon --shape polygon --seed 1 || fail "synthetic.py (polygon)"
"$PYTHON" "$SRC/scripts/fxrip/synthetic.py" --out cylinder --shape cylinder --seed 2 || fail "synthetic.py (cylinder)"

if ! "${FXRIP[@]}" track --sequence polygon/sequence.json --pick 260,280 --method pma nr nrplus \
  --out polygon_track.csv >polygon_track.log 2>&1; then
  cat polygon_track.log
  fail "track --sequence polygon/sequence.json"
fi

# the cylinder through the other inputs: marker clicks 1-3 px off the true centres, in a file
"$PYTHON" - <<'PYTHON' || fail "writing the cylinder's inputs"
import json
import numpy as np
meta = json.load(open("cylinder/sequence.json"))
clicks = np.array([f["refs"] for f in meta["frames"]]) + np.random.default_rng(3).uniform(-3, 3, (6, 3, 2))
with open("cylinder_refs.csv", "w") as f:
    f.write("x1,y1,x2,y2,x3,y3\n")
    for row in clicks.reshape(6, 6):
        f.write(",".join(f"{v:.2f}" for v in row) + "\n")
with open("cylinder_args", "w") as f:
    f.write(" ".join("cylinder/" + fr["image"] for fr in meta["frames"]) + "\n")
    f.write(" ".join(repr(fr["time"]) for fr in meta["frames"]) + "\n")
    f.write(repr(meta["pixel_scale"]) + "\n")
PYTHON
{ read -r -a cylinder_images; read -r -a cylinder_times; read -r cylinder_scale; } <cylinder_args
if ! "${FXRIP[@]}" track --images "${cylinder_images[@]}" --times "${cylinder_times[@]}" --scale "$cylinder_scale" \
  --refs-file cylinder_refs.csv --refine-refs 10 --pick 260,280 --method pma nr nrplus \
  --out cylinder_track.csv >cylinder_track.log 2>&1; then
  cat cylinder_track.log
  fail "track --images ... --refs-file cylinder_refs.csv"
fi

"$PYTHON" - <<'PYTHON' || fail "the tracked velocities and rotations (above)"
import csv, json, sys
import numpy as np
ok = True
for name in ("polygon", "cylinder"):
    truth = json.load(open(f"{name}/sequence.json"))["truth"]
    velocity = np.array(truth["velocity_m_s"])
    angles = [f["angle_deg"] for f in truth["frames"]]
    rows = list(csv.DictReader(open(f"{name}_track.csv")))
    for method in ("pma", "nr", "nrplus"):
        mine = [r for r in rows if r["method"] == method]
        if len(mine) != 5:
            print(f"FAIL: {name} {method}: {len(mine)} rows, expected 5 pairs")
            ok = False
            continue
        v_err = [np.linalg.norm(np.array([float(r["vx"]), float(r["vy"])]) - velocity) / np.linalg.norm(velocity) for r in mine]
        a_err = [abs(float(r["rotation_deg"]) - (angles[int(r["frame_b"])] - angles[int(r["frame_a"])])) for r in mine]
        w_err = [abs(float(r["angular_velocity"]) - truth["angular_velocity_rad_s"]) / truth["angular_velocity_rad_s"] for r in mine]
        print(f"{name} {method}: velocity error max {100 * max(v_err):.2f} %, rotation error mean {np.mean(a_err):.2f} "
              f"max {max(a_err):.2f} deg, angular velocity error max {100 * max(w_err):.1f} %")
        if max(v_err) > 0.02 or max(a_err) > 1.0:
            print(f"FAIL: {name} {method}: velocity errors {np.round(v_err, 4)} (at most 0.02), "
                  f"rotation errors {np.round(a_err, 2)} deg (at most 1)")
            ok = False
sys.exit(0 if ok else 1)
PYTHON

# 3. align: frame 3 of the polygon onto frame 0, from marker clicks 2 px off, snapped to the markers
read -r -a align_args < <("$PYTHON" -c '
import json
f = json.load(open("polygon/sequence.json"))["frames"]
print(" ".join(f"{x + 2:.2f},{y - 1.5:.2f}" for x, y in f[3]["refs"]), " ".join(f"{x:.3f},{y:.3f}" for x, y in f[0]["refs"]))')
if ! "${FXRIP[@]}" align --image polygon/frame_03.png --refs "${align_args[@]:0:3}" --target-refs "${align_args[@]:3:3}" \
  --refine-refs 10 --out aligned_03.png --matrix-out aligned_03.json >align.log 2>&1; then
  cat align.log
  fail "align polygon/frame_03.png"
fi
"$PYTHON" - <<'PYTHON' || fail "align did not recover frame 3's distortion (above)"
import json, os, sys
import cv2
import numpy as np
sys.path.insert(0, os.path.join(os.environ["FXRIP_SRC"], "scripts"))
from fxrip.alignment import apply_affine
meta = json.load(open("polygon/sequence.json"))
truth = meta["truth"]["frames"][3]
distortion = np.array(truth["distortion"])
inverse = np.linalg.inv(np.vstack([distortion, [0, 0, 1]]))[:2]
found = json.load(open("aligned_03.json"))
matrix = np.array(found["matrix"])
marker_error = np.linalg.norm(apply_affine(matrix, meta["frames"][3]["refs"]) - np.array(meta["frames"][0]["refs"]), axis=1).max()
image = cv2.imread("aligned_03.png", cv2.IMREAD_UNCHANGED).astype(float)
cx, cy = truth["centre_px"]
window = image[int(cy) - 70:int(cy) + 71, int(cx) - 70:int(cx) + 71]
dark = np.clip(np.percentile(window, 90) - window, 0, None)
dark = np.where(dark > 0.5 * dark.max(), dark, 0)
ys, xs = np.mgrid[int(cy) - 70:int(cy) + 71, int(cx) - 70:int(cx) + 71]
centroid = np.array([(dark * xs).sum(), (dark * ys).sum()]) / dark.sum()
centre_error = np.linalg.norm(centroid - [cx, cy])
matrix_error = np.abs(matrix[:, :2] - inverse[:, :2]).max()
print(f"align: matrix error {matrix_error:.2e}, markers {marker_error:.3f} px, fragment centroid {centre_error:.3f} px")
sys.exit(0 if matrix_error < 1e-3 and marker_error < 0.1 and centre_error < 0.3 else 1)
PYTHON

# 4. alignment-error against the actual error of perturbed reference points
read -r -a refs_01 < <("$PYTHON" -c '
import json
print(" ".join(f"{x:.3f},{y:.3f}" for x, y in json.load(open("polygon/sequence.json"))["frames"][1]["refs"]))')
if ! "${FXRIP[@]}" alignment-error --refs "${refs_01[@]}" --radius 5 --samples 40 --seed 1 --image polygon/frame_01.png \
  --grid 15,12 --out alignment_error.csv >alignment_error.log 2>&1; then
  cat alignment_error.log
  fail "alignment-error"
fi
"$PYTHON" - <<'PYTHON' || fail "alignment-error's estimate against the actual error (above)"
import csv, json, os, sys
import numpy as np
sys.path.insert(0, os.path.join(os.environ["FXRIP_SRC"], "scripts"))
from fxrip.alignment import apply_affine, perturbations
meta = json.load(open("polygon/sequence.json"))
refs_0, refs_1 = np.array(meta["frames"][0]["refs"]), np.array(meta["frames"][1]["refs"])
distortion = np.array(meta["truth"]["frames"][1]["distortion"])
perfect = np.linalg.inv(np.vstack([distortion, [0, 0, 1]]))[:2]  # frame 1 -> reference frame, exactly
rows = list(csv.DictReader(open("alignment_error.csv")))
points = np.array([[float(r["x"]), float(r["y"])] for r in rows])
estimate = {k: np.array([float(r[k]) for r in rows]) for k in ("mean", "std", "max")}
inside = np.array([r["inside"] == "1" for r in rows])
truth_points = apply_affine(perfect, points)

def actual_errors(picks):
    """The error (5.5.3) of the actual alignment of frame 1 onto the reference frame from picked
    markers (n, 3, 2), against the perfect one; the six coefficients of (5.5.1) solved for all
    picks at once, independently of fxrip.alignment."""
    n = len(picks)
    system = np.zeros((n, 6, 6))
    system[:, 0::2, 0:2] = picks
    system[:, 0::2, 2] = 1
    system[:, 1::2, 3:5] = picks
    system[:, 1::2, 5] = 1
    coefficients = np.linalg.solve(system, np.broadcast_to(refs_0.reshape(6), (n, 6))[..., None])[..., 0]
    matrices = coefficients.reshape(n, 2, 3)
    moved = np.einsum("nij,pj->npi", matrices[:, :, :2], points) + matrices[:, None, :, 2]
    return np.linalg.norm(moved - truth_points[None], axis=2)

# (a) the same 40 picks per marker as the estimate (--seed 1), all 64,000 combinations
offsets = perturbations(40, 5.0, np.random.default_rng(1))
a, b, c = (i.ravel() for i in np.meshgrid(*[np.arange(40)] * 3, indexing="ij"))
errors = np.concatenate([actual_errors(refs_1 + np.stack([offsets[0, a[s]], offsets[1, b[s]], offsets[2, c[s]]], axis=1))
                         for s in np.array_split(np.arange(len(a)), 16)])
deviation = {k: np.abs(estimate[k] / v - 1).max() for k, v in (("mean", errors.mean(0)), ("std", errors.std(0)), ("max", errors.max(0)))}
# (b) 4000 other picks, uniform within 5 px: the estimate's averages over the triangle and outside it
other = actual_errors(refs_1 + perturbations(4000, 5.0, np.random.default_rng(11)).transpose(1, 0, 2)).mean(0)
regions = [(label, estimate["mean"][m].mean(), other[m].mean()) for label, m in (("inside", inside), ("outside", ~inside))]
print("alignment-error: per grid point, estimate against the actual error of the same picks: mean, std, max "
      f"within {100 * deviation['mean']:.2f}, {100 * deviation['std']:.2f}, {100 * deviation['max']:.2f} %; "
      + "; ".join(f"mean {label} the triangle {e:.2f} px, actual for other picks {o:.2f} px" for label, e, o in regions))
ok = max(deviation.values()) < 0.03 and all(abs(e / o - 1) < 0.05 for _, e, o in regions)
sys.exit(0 if ok else 1)
PYTHON

# 5. bad input: exit code 2 and a message naming the file or option
expect_input_error() {  # expect_input_error WHAT PATTERN ARGS...
  local what=$1 pattern=$2
  shift 2
  "${FXRIP[@]}" "$@" >bad.log 2>&1
  local code=$?
  if ((code != 2)) || ! grep -q -- "$pattern" bad.log; then
    cat bad.log
    fail "$what: expected exit code 2 and a message with '$pattern', got exit code $code"
  fi
}
echo "not a png" >not_a_png.png
two=(polygon/frame_00.png polygon/frame_01.png)
refs3=(30,30 700,40 380,450)
expect_input_error "missing image" "missing.png: no such image file" track --images missing.png polygon/frame_01.png \
  --times 0 3e-5 --scale 2.5e-4 --refs "${refs3[@]}" --pick 260,280 --out bad.csv
expect_input_error "not a PNG" "not_a_png.png: not a readable image" track --images not_a_png.png polygon/frame_01.png \
  --times 0 3e-5 --scale 2.5e-4 --refs "${refs3[@]}" --pick 260,280 --out bad.csv
expect_input_error "negative scale" "--scale" track --images "${two[@]}" --times 0 3e-5 --scale -1 --refs "${refs3[@]}" \
  --pick 260,280 --out bad.csv
expect_input_error "four reference points" "--refs: expected 3 points" track --images "${two[@]}" --times 0 3e-5 \
  --scale 2.5e-4 --refs "${refs3[@]}" 1,1 --pick 260,280 --out bad.csv
expect_input_error "times not increasing" "times must increase" track --images "${two[@]}" --times 3e-5 0 \
  --scale 2.5e-4 --refs "${refs3[@]}" --pick 260,280 --out bad.csv
expect_input_error "pick far from the fragment" "no closed outline contains" track --images "${two[@]}" --times 0 3e-5 \
  --scale 2.5e-4 --refs "${refs3[@]}" --pick 600,300 --out bad.csv
expect_input_error "missing sequence file" "--sequence nowhere.json: no such file" track --sequence nowhere.json \
  --pick 260,280 --out bad.csv
expect_input_error "collinear reference points" "collinear" alignment-error --refs 0,0 10,10 20,20 --out bad.csv
expect_input_error "malformed point" "--pick: '260;280' is not a point" track --sequence polygon/sequence.json \
  --pick '260;280' --out bad.csv
expect_input_error "unknown method" "--method" track --sequence polygon/sequence.json --pick 260,280 --method fast --out bad.csv

finish "OK: FXRIP recovers the synthetic fragments' velocities, rotations and the frames' distortions; the alignment error estimate matches the actual error"
