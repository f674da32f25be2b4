#!/usr/bin/env bash
# The energy check is meaningful from the first step for a model that starts at rest or receives its
# energy later (issue: a steel SPH block and an FE plate at rest stopped at step 2 with "relative
# energy error 0.54", round-off divided by round-off). Each deck runs to its end on 1 and 2 ranks:
#   at_rest:    the issue's model, both bodies at rest: exit 0, |energy_error| < 1e-9 on every row
#               (the error's scale has a floor of 1e-9 sum m c0^2; the total energy is round-off);
#   piston:     the same at rest, the plate's bottom nodes driven upwards at 20 m/s ([[boundary]]
#               velocity), pushing the block: the external work grows, |energy_error| < 1e-2;
#   detonation: a Comp B charge beside the resting block, lit at t = 1 us ([[detonation]] time): the
#               kinetic energy stays at round-off (< 1e-12 of the final one) until the lighting and
#               the run ends with the products moving; |energy_error| < 0.05 (measured 0.031: the
#               burn's first-order error at 1 mm).
# A real blow-up is still caught: numerical_failure.sh.
# Usage (tests/CMakeLists.txt): bash energy_check_at_rest.sh HVI_EXE SOURCE_DIR WORK_DIR MPIEXEC
set -u
HVI=${1:?usage: energy_check_at_rest.sh HVI_EXE SOURCE_DIR WORK_DIR MPIEXEC}
WORK=${3:?work dir}
MPIEXEC=${4:?mpiexec}
PYTHON=/usr/bin/python3
rm -rf "$WORK" && mkdir -p "$WORK" && cd "$WORK" || exit 1

bodies='
[[material]]
name = "steel"
include = "materials/steel_elastic.toml"
[[body]]
name = "block"
material = "steel"
method = "sph"
spacing = 1e-3
shape = { kind = "box", min = [-5e-3, -5e-3, 0.5e-3], max = [5e-3, 5e-3, 10.5e-3] }
velocity = [0, 0, 0]
[[body]]
name = "plate"
material = "steel"
method = "fem"
spacing = 1e-3
shape = { kind = "box", min = [-10e-3, -10e-3, -5e-3], max = [10e-3, 10e-3, 0] }'
cat > at_rest.toml <<DECK
[run]
end_time = 4e-6
$bodies
DECK
cat > piston.toml <<DECK
[run]
end_time = 4e-6
$bodies
[[boundary]]
body = "plate"
region = { kind = "box", min = [-1, -1, -1], max = [1, 1, -4.9e-3] }
fix = ["z"]
velocity = [0, 0, 20]
DECK
cat > detonation.toml <<DECK
[run]
end_time = 4e-6
$bodies
[[material]]
name = "comp_b"
include = "materials/comp_b_dobratz.toml"
[[body]]
name = "charge"
material = "comp_b"
spacing = 1e-3
shape = { kind = "box", min = [-5e-3, -5e-3, 11e-3], max = [5e-3, 5e-3, 21e-3] }
[[detonation]]
body = "charge"
point = [0, 0, 21e-3]
time = 1e-6
DECK

failures=0
for ranks in 1 2; do
  for deck in at_rest piston detonation; do
    out="out_${deck}_np$ranks"
    timeout 600 "$MPIEXEC" --oversubscribe -n "$ranks" "$HVI" run "$deck.toml" --out "$out" > "$deck.np$ranks.log" 2>&1
    code=$?
    if [ "$code" -ne 0 ]; then
      echo "FAIL: $deck on $ranks ranks: exit code $code"
      tail -3 "$deck.np$ranks.log"
      failures=$((failures + 1))
      continue
    fi
    "$PYTHON" - "$out/history.csv" "$deck" "$ranks" <<'PYTHON' || failures=$((failures + 1))
import csv, sys
path, deck, ranks = sys.argv[1], sys.argv[2], sys.argv[3]
rows = list(csv.DictReader(open(path)))
worst = max(abs(float(r["energy_error"])) for r in rows)
limit = {"at_rest": 1e-9, "piston": 1e-2, "detonation": 0.05}[deck]
ok = worst < limit
last = rows[-1]
what = f"{deck} on {ranks} ranks: {len(rows)} rows to t = {float(last['time']):.3g} s, |energy_error| <= {worst:.2e} (< {limit:g})"
if deck == "piston":
    work = float(last["external_work"])
    ok &= work > 0.0
    what += f", external work {work:.3g} J (> 0)"
if deck == "detonation":
    lit = [r for r in rows if float(r["time"]) < 1e-6]
    moving = float(last["kinetic_energy"]) > 0.0
    still = all(float(r["kinetic_energy"]) < 1e-12 * float(last["kinetic_energy"]) for r in lit)
    ok &= bool(lit) and still and moving
    what += f", at rest before the lighting ({still}), kinetic energy {float(last['kinetic_energy']):.3g} J at the end"
print(("ok   " if ok else "FAIL ") + what)
sys.exit(0 if ok else 1)
PYTHON
  done
done
if [ "$failures" -ne 0 ]; then
  echo "$failures failure(s)"
  exit 1
fi
echo "models at rest run, and are judged against their own energy scale"
