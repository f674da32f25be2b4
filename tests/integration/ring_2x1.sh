#!/usr/bin/env bash
# The thesis's Application I (chapter 6) as decks/ring_2x1.toml sets it up (Comp B with programmed
# burn in a CS + Lemaitre ring steel ring, 2:1), at a 2 mm spacing instead of 1.2 mm (3900 ring
# particles; about 60 s on 2 ranks), run to 100 us. The material issue asks that the ring
# detonates, expands and breaks into fragments, with the fastest fragment compared against the
# Gurney estimate and the thesis's measurements. Checked from fragments_000020.csv (100 us):
#   - it broke: at least 5 fragments of at least 1 g (measured 10, 9.8-26.9 g), and none holds
#     more than a quarter of the 213 g ring;
#   - the fragments hold at least 67 % of the ring mass: the thesis recovered 67 % of it as fragments
#     from the water basin (6.1.3), so the real ring's fragments held at least that much; measured
#     83.9 %. (Before a solid's velocity gradient left out the products, the products streaming
#     along the bore failed the ring's whole inner particle layer: 47.8 %.)
#   - the fastest fragment lies in the thesis's measured band, 400-1100 m/s (Fig. 6.4), and below
#     the Gurney estimate for an infinitely long cylinder of this wall, 1090 m/s (the ring is short:
#     the products vent at its ends); measured 449 m/s;
#   - the fragments fly outwards: the velocity of each fragment of at least 1 g within 10 degrees of
#     the radial direction of its centre of mass (measured within 5; debris of a few particles
#     from the ring's ends vents with the products and leaves the plane by up to 17 degrees);
#   - the energy error stays at round-off, below 1e-9: the deck's compatible energy update
#     ([sph] energy) books the work of the detonation's pair forces exactly (measured 1.3e-14; the
#     material update's first-order error is 2.2 % at this coarse spacing).
# Usage (tests/CMakeLists.txt): bash ring_2x1.sh HVI_EXE SOURCE_DIR WORK_DIR MPIEXEC
set -u
HVI=${1:?usage: ring_2x1.sh HVI_EXE SOURCE_DIR WORK_DIR MPIEXEC}
SRC=${2:?source dir}
WORK=${3:?work dir}
MPIEXEC=${4:?mpiexec}
PYTHON=/usr/bin/python3
rm -rf "$WORK" && mkdir -p "$WORK" && cd "$WORK" || exit 1
sed -e 's/^spacing = 1.2e-3/spacing = 2e-3/' -e "s#include = \"materials/#include = \"$SRC/decks/materials/#" \
  "$SRC/decks/ring_2x1.toml" > ring.toml
[[ $(grep -c '^spacing = 2e-3' ring.toml) == 2 ]] || { echo "FAIL: could not coarsen both bodies of ring_2x1.toml"; exit 1; }
start=$(date +%s)
"$MPIEXEC" --oversubscribe -n 2 "$HVI" run ring.toml --out "$WORK/out" > run.log 2>&1 ||
  { tail -20 run.log; echo "FAIL: the deck did not run to its end"; exit 1; }
echo "ring_2x1: $(( $(date +%s) - start )) s on 2 ranks"
"$PYTHON" - "$WORK/out" <<'PYTHON'
import csv, math, sys
out = sys.argv[1]
fragments = list(csv.DictReader(open(out + "/fragments_000020.csv")))
history = list(csv.DictReader(open(out + "/history.csv")))
failures = []
def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        failures.append(what)

ring_mass = 0.213
masses = [float(f["mass"]) for f in fragments]
pieces = [m for m in masses if m >= 1e-3]
check(len(pieces) >= 5, f"{len(pieces)} fragments of at least 1 g (>= 5), {len(fragments)} in all")
largest = max(masses) if masses else 0.0
check(0.0 < largest < 0.25 * ring_mass, f"largest fragment {largest * 1e3:.1f} g (< a quarter of the ring)")
held = sum(masses) / ring_mass
check(held >= 0.67, f"fragments hold {100 * held:.1f} % of the ring mass (>= the 67 % the thesis recovered)")
fastest = max((float(f["speed"]) for f in fragments), default=0.0)
check(400.0 <= fastest <= 1100.0, f"fastest fragment {fastest:.0f} m/s (thesis 400-1100 m/s)")
check(fastest < 1090.0, f"fastest fragment {fastest:.0f} m/s below the Gurney estimate 1090 m/s")
worst = 0.0
for f in (f for f in fragments if float(f["mass"]) >= 1e-3):
    x, y, vx, vy, vz = (float(f[k]) for k in ("x", "y", "vx", "vy", "vz"))
    radial = (x * vx + y * vy) / math.hypot(x, y)
    worst = max(worst, math.degrees(math.acos(max(-1.0, min(1.0, radial / math.sqrt(vx * vx + vy * vy + vz * vz))))))
check(worst < 10.0, f"every fragment of 1 g or more flies within {worst:.1f} degrees of its radial direction (< 10)")
error = max(abs(float(r["energy_error"])) for r in history)
check(error < 1e-9, f"energy error at most {error:.2e} (< 1e-9)")
sys.exit(1 if failures else 0)
PYTHON
