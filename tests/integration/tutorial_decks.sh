#!/usr/bin/env bash
# docs/tutorial.md stays right: every TOML block of it that opens with "# file: NAME.toml" is written
# out and must pass `hvi check` on 2 ranks; the hybrid block is put into the FE deck in place of its
# plate, with the sphere made SPH, as the page says. The figures the page quotes are checked: the
# FE clamp boxes hold 2 x 255 nodes, the FE deck runs to its end on 2 ranks (the sphere slowed from
# -600 m/s, energy error below 1 %), and the SPH deck's first 20 steps run.
# Usage (tests/CMakeLists.txt): bash tutorial_decks.sh HVI_EXE SOURCE_DIR WORK_DIR MPIEXEC
set -u
HVI=${1:?usage: tutorial_decks.sh HVI_EXE SOURCE_DIR WORK_DIR MPIEXEC}
SRC=${2:?source dir}
WORK=${3:?work dir}
MPIEXEC=${4:?mpiexec}
rm -rf "$WORK" && mkdir -p "$WORK" && cd "$WORK" || exit 1
failures=0
fail() {
  echo "FAIL: $*"
  failures=$((failures + 1))
}

python3 - "$SRC/docs/tutorial.md" <<'PY' || fail "could not extract the decks of docs/tutorial.md"
import re, sys
text = open(sys.argv[1]).read()
blocks = re.findall(r"```toml\n(# file: (\S+).*?\n.*?)```", text, re.S)
decks = {name: body for body, name in blocks}
assert {"first_impact_fem.toml", "first_impact_sph.toml", "first_impact_hybrid.toml"} <= set(decks), sorted(decks)
for name in ("first_impact_fem.toml", "first_impact_sph.toml"):
    open(name, "w").write(decks[name])
# The hybrid deck: the FE deck with the hybrid plate's [[body]] and an SPH sphere.
fem = decks["first_impact_fem.toml"]
plate = re.search(r"\[\[body\]\]\nname = \"plate\".*?\n\n", fem, re.S).group(0)
hybrid_plate = decks["first_impact_hybrid.toml"].split("\n", 1)[1].strip() + "\n\n"
hybrid = fem.replace(plate, hybrid_plate)
hybrid = hybrid.replace('method = "fem"\nspacing = 1e-3\nshape = { kind = "sphere"',
                        'method = "sph"\ndistribution = "cylindrical"\nspacing = 0.5e-3\nshape = { kind = "sphere"')
assert hybrid.count('method = "fem"') == 0, "the hybrid deck still has an FE sphere"
open("first_impact_hybrid.toml", "w").write("# file: first_impact_hybrid.toml\n" + hybrid.split("\n", 1)[1])
PY

for deck in first_impact_fem first_impact_sph first_impact_hybrid; do
  code=0
  timeout 600 "$MPIEXEC" --oversubscribe -n 2 "$HVI" check "$deck.toml" >"$deck.check.log" 2>&1 || code=$?
  ((code == 0)) || { fail "$deck: hvi check exited with $code"; tail -5 "$deck.check.log"; }
done
[[ $(grep -c "region): 0 particles, 255 nodes" first_impact_fem.check.log) == 2 ]] ||
  fail "first_impact_fem: the clamp boxes do not hold 255 nodes each: $(grep 'boundary' first_impact_fem.check.log)"
grep -q "plate_core" first_impact_hybrid.check.log && grep -q "plate_ring" first_impact_hybrid.check.log ||
  fail "first_impact_hybrid: hvi check does not list plate_core and plate_ring"

code=0
timeout 600 "$MPIEXEC" --oversubscribe -n 2 "$HVI" run first_impact_fem.toml --out out_fem >fem.run.log 2>&1 || code=$?
((code == 0)) || { fail "first_impact_fem: hvi run exited with $code"; tail -5 fem.run.log; }
python3 - out_fem/history.csv <<'PY' || fail "first_impact_fem: the run's history is not what the page says"
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
first, last = rows[0], rows[-1]
v0, v1 = float(first["velocity_sphere_z"]), float(last["velocity_sphere_z"])
peak = max(float(r["contact_force_plate_sphere"]) for r in rows)
error = max(abs(float(r["energy_error"])) for r in rows)
print(f"first_impact_fem: {last['step']} steps, sphere {v0:.0f} -> {v1:.1f} m/s, peak force {peak / 1e3:.0f} kN, "
      f"largest |energy error| {error:.2e}")
assert abs(v0 + 600) < 1e-6 and v1 > -400 and peak > 0 and error < 1e-2
PY

code=0
timeout 600 "$MPIEXEC" --oversubscribe -n 2 "$HVI" run first_impact_sph.toml --out out_sph --max-steps 20 >sph.run.log 2>&1 || code=$?
((code == 0)) || { fail "first_impact_sph: 20 steps exited with $code"; tail -5 sph.run.log; }

if ((failures > 0)); then
  echo "$failures failure(s)"
  exit 1
fi
echo "the decks of docs/tutorial.md run"
