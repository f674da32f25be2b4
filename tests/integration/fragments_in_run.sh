#!/usr/bin/env bash
# Fragment detection inside a run and the impact metrics at its end (docs/deck.md [fragments],
# [metrics]; docs/output.md fragments_*.csv, /particles/fragment, metrics.csv), on 1 and 2 ranks.
#   1. A 4340 steel bar (Johnson-Cook damage) torn apart at +-400 m/s, next to a "witness" block
#      left out of the clustering: the bar breaks into two halves; in every output the fragment
#      masses plus the dust (bar particles of fragment 0 in the .h5) add up to the bar's mass and
#      their momenta to the bar's momentum; each fragment's particle count and mass match the
#      /particles/fragment field; the witness is fragment -1; initial_position is written; 1 and 2
#      ranks find the same fragments; `hvi fragments OUTPUT --bodies 0` afterwards (1 and 2 ranks)
#      writes the same table, byte for byte.
#   2. Free flight with known answers: an elastic sphere at 100 m/s, 30 degrees off the impact
#      direction -z, and a target block moving along -z at 20 m/s, never touching: residual velocity
#      100 m/s, deflection 30 deg, release velocity -86.6 m/s (still moving in), no release time,
#      no length reduction, no rotation, crater depth = bulge = 20 m/s x 10 us, penetration 0, and
#      contact forces of zero (no contact).
# Without h5py (Debian's /usr/bin/python3) the test is skipped (exit 0, with a message).
# Usage (tests/CMakeLists.txt): bash fragments_in_run.sh HVI_EXE SOURCE_DIR WORK_DIR MPIEXEC
set -u
HVI=${1:?usage: fragments_in_run.sh HVI_EXE SOURCE_DIR WORK_DIR MPIEXEC}
WORK=${3:?work dir}
MPIEXEC=${4:?mpiexec}
PYTHON=/usr/bin/python3
if ! "$PYTHON" -c 'import h5py, numpy' 2>/dev/null; then
  echo "SKIPPED: $PYTHON cannot import h5py and numpy (Debian: apt-get install python3-h5py python3-numpy)"
  exit 0
fi
rm -rf "$WORK" && mkdir -p "$WORK" && cd "$WORK" || exit 1

cat > torn_bar.toml <<'DECK'
[run]
end_time = 12e-6
[output]
interval = 6e-6
history_interval = 0.5e-6
[[material]]
name = "steel"
include = "materials/steel_4340_jc.toml"
[[body]]
name = "bar"
material = "steel"
spacing = 0.5e-3
shape = { kind = "box", min = [-6e-3, -1.5e-3, -1.5e-3], max = [6e-3, 1.5e-3, 1.5e-3] }
[[body]]
name = "witness"
material = "steel"
spacing = 0.5e-3
shape = { kind = "box", min = [-1e-3, 6e-3, -1e-3], max = [1e-3, 8e-3, 1e-3] }
velocity = [0, 30, 0]
[[initial]]
body = "bar"
region = { kind = "box", min = [-1, -1, -1], max = [0, 1, 1] }
velocity = [-400, 0, 0]
[[initial]]
body = "bar"
region = { kind = "box", min = [0, -1, -1], max = [1, 1, 1] }
velocity = [400, 0, 0]
[fragments]
bodies = ["bar"]
DECK

cat > free_flight.toml <<'DECK'
[run]
end_time = 10e-6
[output]
history_interval = 0.5e-6
[[material]]
name = "steel"
include = "materials/steel_elastic.toml"
[[body]]
name = "sphere"
material = "steel"
spacing = 0.5e-3
shape = { kind = "sphere", radius = 2e-3, center = [0, 0, 5e-3] }
velocity = [50, 0, -86.60254037844386]
[[body]]
name = "plate"
material = "steel"
spacing = 0.5e-3
shape = { kind = "box", min = [-6e-3, -6e-3, -2e-3], max = [6e-3, 6e-3, 0] }
velocity = [0, 0, -20]
[metrics]
impactor = "sphere"
target = "plate"
direction = [0, 0, -1]
DECK

failed=0
for ranks in 1 2; do
  for deck in torn_bar free_flight; do
    if ! timeout 600 "$MPIEXEC" --oversubscribe -n $ranks "$HVI" run $deck.toml --out "out_${deck}_$ranks" > "$deck.$ranks.log" 2>&1; then
      echo "FAIL: $deck on $ranks ranks did not run:"; tail -5 "$deck.$ranks.log"; failed=1
    fi
  done
done
[ $failed -eq 0 ] || exit 1

# hvi fragments on the last output, restricted to the bar (body 0), must reproduce the in-run table.
for ranks in 1 2; do
  "$MPIEXEC" --oversubscribe -n $ranks "$HVI" fragments out_torn_bar_1/output_000002.h5 --bodies 0 \
    --csv "after_run_$ranks.csv" > "after_run_$ranks.log" 2>&1 || { echo "FAIL: hvi fragments --bodies 0 on $ranks ranks"; failed=1; }
  cmp -s "after_run_$ranks.csv" out_torn_bar_1/fragments_000002.csv ||
    { echo "FAIL: hvi fragments --bodies 0 ($ranks ranks) differs from the in-run table"; failed=1; }
done
[ $failed -eq 0 ] || exit 1

"$PYTHON" - <<'PYTHON'
import csv, glob, math, sys
import h5py, numpy as np

failures = []
def check(ok, what):
    if not ok:
        failures.append(what)

def table(path):
    with open(path) as f:
        return [{k: float(v) for k, v in row.items()} for row in csv.DictReader(f)]

found = {}
for ranks in (1, 2):
    out = f"out_torn_bar_{ranks}"
    outputs = sorted(glob.glob(f"{out}/output_*.h5"))
    check(len(outputs) == 3, f"{out}: expected 3 field outputs, got {len(outputs)}")
    for h5 in outputs:
        index = h5[-9:-3]
        rows = table(f"{out}/fragments_{index}.csv")
        with h5py.File(h5, "r") as f:
            p = f["particles"]
            check("fragment" in p and p["fragment"].dtype == np.int64, f"{h5}: no int64 /particles/fragment")
            check("initial_position" in p, f"{h5}: no /particles/initial_position")
            frag, body, m, v = p["fragment"][:], p["body"][:], p["mass"][:], p["velocity"][:]
        bar = body == 0
        check(np.all(frag[~bar] == -1), f"{h5}: the witness is not fragment -1")
        check(np.all(frag[bar] >= 0), f"{h5}: a bar particle has no fragment id")
        bar_mass = m[bar].sum()
        dust = bar & (frag == 0)
        total = sum(r["mass"] for r in rows) + m[dust].sum()
        check(abs(total - bar_mass) <= 1e-12 * bar_mass, f"{h5}: fragments + dust {total} != bar mass {bar_mass}")
        momentum = sum(np.array([r["vx"], r["vy"], r["vz"]]) * r["mass"] for r in rows) if rows else np.zeros(3)
        momentum = momentum + (m[dust, None] * v[dust]).sum(axis=0)
        scale = (m[bar, None] * np.abs(v[bar])).sum()
        err = np.abs(momentum - (m[bar, None] * v[bar]).sum(axis=0)).max()
        check(err <= 1e-9 * scale, f"{h5}: fragment momenta off the bar's momentum by {err} (scale {scale})")
        for r in rows:
            k = int(r["fragment"])
            check(int(r["particles"]) == int((frag == k).sum()), f"{h5}: fragment {k} particle count differs from the field")
            check(abs(r["mass"] - m[frag == k].sum()) <= 1e-12 * bar_mass, f"{h5}: fragment {k} mass differs from the field")
        masses = [r["mass"] for r in rows]
        check(masses == sorted(masses, reverse=True), f"{h5}: table not largest first")
    if ranks == 1:
        # hvi fragments --bodies 0 counts the bar's dust only: the witness is in no total.
        import re
        for log in ("after_run_1.log", "after_run_2.log"):
            m = re.search(r"dust:\s+(\d+) particles", open(log).read())
            check(m is not None and int(m.group(1)) == int(dust.sum()),
                  f"{log}: dust {m.group(1) if m else None} != {int(dust.sum())} bar particles of fragment 0")
    last = table(f"{out}/fragments_000002.csv")
    check(len(last) == 2, f"{out}: the torn bar should end in 2 fragments, found {len(last)}")
    if len(last) == 2:
        check(last[0]["vx"] * last[1]["vx"] < 0, f"{out}: the two halves do not fly apart")
    found[ranks] = last
if len(found[1]) == len(found[2]):
    for a, b in zip(found[1], found[2]):
        check(a["particles"] == b["particles"] and abs(a["mass"] - b["mass"]) <= 1e-12 * a["mass"]
              and abs(a["vx"] - b["vx"]) <= 1e-8 * abs(a["vx"]), f"1 and 2 ranks differ: {a} vs {b}")

# Free flight: known metric values.
expected = {"residual_velocity": 100.0, "deflection_angle": 30.0, "release_velocity": -86.60254037844386,
            "length_reduction": 0.0, "rotation_rate": 0.0, "crater_depth": 2e-4, "bulge": 2e-4,
            "depth_of_penetration": 0.0, "contact_force_max_sphere": 0.0, "contact_force_max_plate": 0.0,
            "largest_fragment_mass_fraction": 1.0}
tolerance = {"residual_velocity": 1e-9, "deflection_angle": 1e-9, "release_velocity": 1e-9, "length_reduction": 1e-12,
             "rotation_rate": 1e-6, "crater_depth": 1e-12, "bulge": 1e-12, "depth_of_penetration": 1e-12,
             "contact_force_max_sphere": 1e-6, "contact_force_max_plate": 1e-6, "largest_fragment_mass_fraction": 1e-15}
metrics = {}
for ranks in (1, 2):
    with open(f"out_free_flight_{ranks}/metrics.csv") as f:
        values = {row["metric"]: float(row["value"]) for row in csv.DictReader(f)}
    metrics[ranks] = values
    for name, value in expected.items():
        got = values.get(name, float("nan"))
        check(abs(got - value) <= tolerance[name], f"free flight on {ranks} ranks: {name} = {got}, expected {value}")
    check(math.isnan(values.get("release_time", 0.0)), f"free flight on {ranks} ranks: a release time without contact")
for name in metrics[1]:
    a, b = metrics[1][name], metrics[2].get(name, float("nan"))
    check((math.isnan(a) and math.isnan(b)) or abs(a - b) <= 1e-9 * max(1.0, abs(a)),
          f"metric {name}: 1 rank {a}, 2 ranks {b}")

if failures:
    print("\n".join("FAIL: " + f for f in failures))
    sys.exit(1)
print("fragments add up to the bodies; metrics match the free-flight answers on 1 and 2 ranks")
PYTHON
