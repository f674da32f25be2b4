#!/usr/bin/env bash
# hvi radiograph and FXRIP (thesis 5.5.3's numerical validation, on a body whose motion is known):
# an elastic steel rod (24 x 6 x 6 mm, FE) flies at (300, 0, 50) m/s spinning at 10 000 rad/s about
# the beam axis y, 100 us, a field output every 20 us (hvi run on 2 ranks). Checked:
#   1. hvi radiograph on 1 and on 2 ranks writes the same PNGs and sequence.json, byte for byte;
#      the PNGs are 16-bit greyscale of the asked size (read back by OpenCV).
#   2. Its truth, against the motion: each frame's projected centre moves by v t / pixel (within
#      0.05 px) and the rod's principal axis turns by omega t (within 0.05 degrees); the open beam
#      reads 65535 and the rod's middle (5 x 5 px) exp(-mu rho 6 mm) within 2 % (Beer-Lambert).
#   3. FXRIP (scripts/fxrip) on radiographs with 1 % noise, from three anodes' worth of parallax
#      (point sources 1 m before the rod, 5 mm apart, the detector 0.2 m behind it: the markers move
#      8.5 px a frame): PMA, NR and NR+ give every pair's velocity within 2 % of the truth and its
#      rotation within 1 degree (the thesis's NR errors were about 1 degree, Fig. 5.21). The rod
#      looks the same turned by half a turn, so the rotation is compared modulo 180 degrees.
#      Measured: velocity within 0.48 %, rotation within 0.18 (PMA), 0.11 (NR), 0.12 (NR+) degrees.
#   4. Bad input exits 2: no outputs, a bad --beam, --anode-spacing without --source-distance.
#   5. FXRIP's window (scripts/fxrip/gui.py) under Xvfb, picked and tracked from the command line:
#      its screenshot shows the frame's Canny outline and the pick, its table the batch's velocities
#      (the window tracks the same images through the same code: the rows agree to the table's 0.1 m/s).
#   6. With the run's [fragments] on, the truth also gives the largest fragment: for an intact SPH
#      rod, the whole body.
# About 10 s.
# Usage (tests/CMakeLists.txt): bash radiograph_fxrip.sh HVI_EXE SOURCE_DIR WORK_DIR MPIEXEC
set -u
HVI=${1:?usage: radiograph_fxrip.sh HVI_EXE SOURCE_DIR WORK_DIR MPIEXEC}
SRC=${2:?source dir}
WORK=${3:?work dir}
MPIEXEC=${4:?mpiexec}
PYTHON=/usr/bin/python3
export PYTHONDONTWRITEBYTECODE=1
source "$SRC/tests/support/integration.sh"
if ! "$PYTHON" -c 'import cv2' 2>/dev/null; then
  echo "SKIPPED: $PYTHON cannot import cv2 (Debian: apt-get install python3-opencv)"
  exit 0
fi
rm -rf "$WORK" && mkdir -p "$WORK" && cd "$WORK" || exit 1
export OMPI_MCA_odls_base_sigkill_timeout=0

cat >rod.toml <<TOML
[run]
end_time = 100e-6
[output]
interval = 20e-6
[[material]]
name = "steel"
include = "$SRC/decks/materials/steel_elastic.toml"
[[body]]
name = "rod"
material = "steel"
method = "fem"
spacing = 1e-3
shape = { kind = "box", min = [-12e-3, -3e-3, -3e-3], max = [12e-3, 3e-3, 3e-3] }
[[initial]]
body = "rod"
velocity = [300, 0, 50]
angular_velocity = [0, 10000, 0]
center = [0, 0, 0]
TOML
"$MPIEXEC" --oversubscribe -n 2 "$HVI" run rod.toml --out run >run.log 2>&1 || fail "the rod deck failed: $(tail -3 run.log)"

# 1. The same images on 1 and 2 ranks.
"$HVI" radiograph run --out rg1 --size 640,400 >rg1.log 2>&1 || fail "hvi radiograph failed: $(cat rg1.log)"
"$MPIEXEC" --oversubscribe -n 2 "$HVI" radiograph run --out rg2 --size 640,400 >rg2.log 2>&1 ||
  fail "hvi radiograph on 2 ranks failed: $(cat rg2.log)"
for file in rg1/*; do
  cmp -s "$file" "rg2/$(basename "$file")" || fail "$(basename "$file") differs between 1 and 2 ranks"
done
echo "== $(ls rg1 | wc -l) files the same on 1 and 2 ranks"

# 2. The truth against the motion, and the intensities.
"$PYTHON" - rg1 <<'PY' || fail "the radiographs do not show the rod's motion"
import json, math, sys, cv2, numpy as np
folder = sys.argv[1]
seq = json.load(open(folder + "/sequence.json"))
px = seq["pixel_scale"]
first = seq["truth"]["frames"][0]["bodies"][0]
worst_c = worst_a = 0.0
for frame in seq["truth"]["frames"]:
    t, body = frame["time"], frame["bodies"][0]
    # Image x is +x, image y is -z (down).
    expected = (first["centre_px"][0] + 300 * t / px, first["centre_px"][1] - 50 * t / px)
    worst_c = max(worst_c, math.hypot(body["centre_px"][0] - expected[0], body["centre_px"][1] - expected[1]))
    # A turn about +y is clockwise on an image whose right is +x and up is +z.
    worst_a = max(worst_a, abs(body["angle_deg"] - first["angle_deg"] + math.degrees(10000 * t)))
image = cv2.imread(folder + "/" + seq["frames"][0]["image"], cv2.IMREAD_UNCHANGED)
ok = image is not None and image.dtype == np.uint16 and image.shape == (400, 640)
u, v = (int(round(c)) for c in first["centre_px"])
middle = image[v - 2:v + 3, u - 2:u + 3].mean() / 65535.0
expected_middle = math.exp(-0.03 * 7850 * 6e-3)
print("   centre within %.3f px of v t, angle within %.3f deg of omega t; open beam %d, middle %.4f (Beer-Lambert %.4f)"
      % (worst_c, worst_a, image[5, 320], middle, expected_middle))
ok = ok and worst_c < 0.05 and worst_a < 0.05 and image[5, 320] == 65535 and abs(middle / expected_middle - 1) < 0.02
sys.exit(0 if ok else 1)
PY

# 3. FXRIP on noisy radiographs with parallax.
"$HVI" radiograph run --out parallax --size 640,400 --noise 0.01 --source-distance 1.0 --anode-spacing 0.005 \
  --detector-distance 0.2 >parallax.log 2>&1 || fail "hvi radiograph with anodes failed: $(cat parallax.log)"
pick=$("$PYTHON" -c 'import json,sys; c=json.load(open(sys.argv[1]))["truth"]["frames"][0]["bodies"][0]["centre_px"]; print("%d,%d" % tuple(c))' parallax/sequence.json)
"$PYTHON" "$SRC/scripts/fxrip/fxrip.py" track --sequence parallax/sequence.json --pick "$pick" --method pma nr nrplus \
  --out track.csv >track.log 2>&1 || fail "fxrip track failed: $(tail -3 track.log)"
"$PYTHON" - parallax/sequence.json track.csv <<'PY' || fail "FXRIP's velocities or rotations are off"
import csv, json, math, sys
seq = json.load(open(sys.argv[1]))
angles = [f["bodies"][0]["angle_deg"] for f in seq["truth"]["frames"]]
ok = True
worst = {}
for row in csv.DictReader(open(sys.argv[2])):
    a, b = int(row["frame_a"]), int(row["frame_b"])
    dv = math.hypot(float(row["vx"]) - 300.0, float(row["vy"]) - 50.0) / math.hypot(300.0, 50.0)
    turn = float(row["rotation_deg"]) - (angles[b] - angles[a])
    turn = (turn + 90.0) % 180.0 - 90.0  # the rod is the same turned by half a turn
    w = worst.setdefault(row["method"], [0.0, 0.0])
    w[0], w[1] = max(w[0], dv), max(w[1], abs(turn))
    ok = ok and dv < 0.02 and abs(turn) < 1.0
for method, (dv, turn) in worst.items():
    print("   %-7s velocity within %.2f %%, rotation within %.2f deg" % (method, 100 * dv, turn))
sys.exit(0 if ok and len(worst) == 3 else 1)
PY

# 5. The window (scripts/fxrip/gui.py) under Xvfb: the fragment picked and Track pressed from the
# command line, a screenshot saved. It must show the frame with its Canny outline (red) and the
# pick (green), and its table the same velocities as the batch tracking's.
if command -v xvfb-run >/dev/null && "$PYTHON" -c 'import tkinter' 2>/dev/null; then
  xvfb-run -a -s "-screen 0 1280x900x24" "$PYTHON" "$SRC/scripts/fxrip/fxrip.py" gui --sequence parallax/sequence.json \
    --pick "$pick" --track --screenshot gui.png >gui.log 2>&1 || fail "fxrip gui failed: $(tail -3 gui.log)"
  "$PYTHON" - gui.png gui.log track.csv <<'PY' || fail "the window's screenshot or table is wrong"
import csv, re, sys, cv2, numpy as np
shot = cv2.imread(sys.argv[1], cv2.IMREAD_COLOR)
if shot is None:
    sys.exit("no screenshot")
b, g, r = (shot[:, :, c].astype(int) for c in range(3))
red = int(np.sum((r > 200) & (g < 90) & (b < 90)))
green = int(np.sum((g > 200) & (r < 150) & (b < 150)))
rows = re.findall(r"^(\w+) (\d)->(\d): v = \(([-\d.]+), ([-\d.]+)\) m/s", open(sys.argv[2]).read(), re.M)
batch = {(row["method"], row["frame_a"]): (float(row["vx"]), float(row["vy"])) for row in csv.DictReader(open(sys.argv[3]))}
worst = max(abs(float(vx) - batch[(m, a)][0]) + abs(float(vy) - batch[(m, a)][1]) for m, a, _, vx, vy in rows)
print("   window %dx%d px, %d outline (red) and %d pick (green) pixels, %d table rows, velocities within %.1f m/s of the batch's"
      % (shot.shape[1], shot.shape[0], red, green, len(rows), worst))
sys.exit(0 if red > 200 and green > 5 and len(rows) == 15 and worst < 0.2 else 1)
PY
else
  echo "   (no xvfb-run or tkinter: the window is not tested; Debian: apt-get install xvfb python3-tk)"
fi

# 6. With the run's fragment detection on, the truth gives the largest fragment too: an intact SPH rod
# is one fragment, the whole body.
sed -e 's/^method = "fem"$//' -e 's/^end_time = 100e-6$/end_time = 10e-6/' -e 's/^interval = 20e-6$/interval = 10e-6/' rod.toml >rod_sph.toml
printf '[fragments]\n' >>rod_sph.toml
"$MPIEXEC" --oversubscribe -n 2 "$HVI" run rod_sph.toml --out run_sph >run_sph.log 2>&1 || fail "the SPH rod failed: $(tail -3 run_sph.log)"
"$HVI" radiograph run_sph --out rg_sph >rg_sph.log 2>&1 || fail "hvi radiograph of the SPH rod failed: $(cat rg_sph.log)"
"$PYTHON" - rg_sph/sequence.json <<'PY' || fail "the largest fragment is not the intact rod"
import json, sys
frames = json.load(open(sys.argv[1]))["truth"]["frames"]
ok = len(frames) == 2
for f in frames:
    body, fragment = f["bodies"][0], f.get("largest_fragment")
    ok = ok and fragment is not None and fragment["mass"] == body["mass"] and fragment["centre_px"] == body["centre_px"]
print("   largest fragment of the SPH rod: %s" % ("the whole body in both frames" if ok else frames))
sys.exit(0 if ok else 1)
PY

# 4. Bad input.
expect_exit2() {
  local what=$1 pattern=$2
  shift 2
  local code=0
  "$HVI" radiograph "$@" >bad.log 2>&1 || code=$?
  if ((code != 2)) || ! grep -qE -- "$pattern" bad.log; then
    fail "$what: exit $code, expected 2 with '$pattern': $(cat bad.log)"
  else
    echo "   $what: $(head -1 bad.log)"
  fi
}
expect_exit2 "no outputs" "holds no field outputs" rg1
expect_exit2 "bad beam" "'--beam': expected x, y or z" run --beam w
expect_exit2 "anodes without a source" "'--anode-spacing': needs --source-distance" run --anode-spacing 0.01

finish "hvi radiograph: the rod's motion in the images, and FXRIP finds it"
