#!/usr/bin/env bash
# hvi v50 (docs/sweep.md "The ballistic limit") on tests/data/decks/perforation_fem.toml (a blunt
# steel cylinder on a clamped 2 mm aluminium plate, FE), 20 us shots on 2 ranks each, bisection
# between 100 and 600 m/s to 250 m/s, and two more shots (--also 450,800) for the fit:
#   1. the shots run in the bisection's order (100, 600, 350, then 450 and 800), each one's
#      perforated and residual velocity in v50.csv are its metrics.csv's; the final bracket holds
#      (the low end stopped, the high end perforated, no wider than the tolerance) and v50 is its
#      middle;
#   2. the Recht-Ipson fit in v50_fit.csv (4 perforating shots: a, p and v_bl) is the least-squares
#      optimum: an independent brute-force search over (p, v_bl) with the best a for each, in
#      Python, finds no better residual and the same v_bl within 1 m/s;
#   3. the same command again reruns nothing (every shot kept) and writes the same v50.csv;
#   4. a --low that perforates exits 1 with a message; no {speed} in a --set, no --high, a deck
#      without [metrics] exit 2 with a message.
# About 30 s.
# Usage (tests/CMakeLists.txt): bash v50.sh HVI_EXE SOURCE_DIR WORK_DIR MPIEXEC
# processors: 2
set -u
HVI=${1:?usage: v50.sh HVI_EXE SOURCE_DIR WORK_DIR MPIEXEC}
SRC=${2:?source dir}
WORK=${3:?work dir}
MPIEXEC=${4:?mpiexec}
PYTHON=/usr/bin/python3
rm -rf "$WORK" && mkdir -p "$WORK" && cd "$WORK" || exit 1
failures=0
fail() {
  echo "FAIL: $*"
  failures=$((failures + 1))
}
cp -r "$SRC/tests/data/decks/materials" .
sed -e 's/SPEED/100/; s/END/20e-6/' "$SRC/tests/data/decks/perforation_fem.toml" >plate.toml
V50=(--set 'body.projectile.velocity=[0, 0, -{speed}]' --ranks 2 --mpiexec "$MPIEXEC")

# ---- 1. the bisection
if ! "$HVI" v50 plate.toml --low 100 --high 600 --tolerance 250 --also 450,800 "${V50[@]}" --out v50 >v50.log 2>&1; then
  fail "hvi v50 exited with an error"; cat v50.log
fi
cat v50.log
"$PYTHON" - <<'PYTHON' || failures=$((failures + 1))
import csv, itertools, math, sys
rows = list(csv.DictReader(open("v50/v50.csv")))
shots, v50 = rows[:-1], float(rows[-1]["perforated"])
problems = []
order = [float(r["speed_m_s"]) for r in shots]
if order != [100, 600, 350, 450, 800]:
    problems.append(f"shots ran at {order}, expected 100, 600, 350, 450, 800")
for r in shots:
    m = {x["metric"]: x["value"] for x in csv.DictReader(open(f"v50/v_{r['speed_m_s']}/metrics.csv"))}
    if int(float(m["perforated"])) != int(r["perforated"]) or not math.isclose(float(m["residual_velocity"]), float(r["residual_velocity_m_s"]), rel_tol=1e-9):
        problems.append(f"v50.csv row {r} disagrees with its metrics.csv {m['perforated']}, {m['residual_velocity']}")
perforated = {float(r["speed_m_s"]): r["perforated"] == "1" for r in shots}
fit = {x["quantity"]: float(x["value"]) for x in csv.DictReader(open("v50/v50_fit.csv"))}
low, high = fit["stopped_at"], fit["perforated_at"]
if perforated.get(low) is not False or perforated.get(high) is not True or high - low > 250 or v50 != (low + high) / 2:
    problems.append(f"the bracket [{low}, {high}] with v50 {v50} does not hold")

# ---- 2. the fit against a brute-force search
v = [float(r["speed_m_s"]) for r in shots if r["perforated"] == "1" and float(r["speed_m_s"]) > low]
y = [float(r["residual_velocity_m_s"]) for r in shots if r["perforated"] == "1" and float(r["speed_m_s"]) > low]
def best(p, v_bl):
    f = [max(s**p - v_bl**p, 0.0) ** (1 / p) for s in v]
    a = sum(fi * yi for fi, yi in zip(f, y)) / sum(fi * fi for fi in f)
    return sum((yi - a * fi) ** 2 for fi, yi in zip(f, y)), a
def search(ps, vs):
    return min((best(p, b)[0], p, b) for p in ps for b in vs)
s, p, b = search([1 + 0.05 * k for k in range(181)], [low + (min(v) - low) * k / 400 for k in range(400)])
for _ in range(3):  # refine around the best grid point
    s, p, b = search([p * (1 + 0.002 * k) for k in range(-20, 21)], [b + 0.05 * k * (min(v) - low) / 400 for k in range(-40, 41) if low <= b + 0.05 * k * (min(v) - low) / 400 < min(v)])
rms_brute = math.sqrt(s / len(v))
print(f"v50 fit: hvi a {fit['recht_ipson_a']:.4f} p {fit['recht_ipson_p']:.3f} v_bl {fit['recht_ipson_v_bl']:.2f} rms {fit['recht_ipson_rms']:.3f}; "
      f"brute force p {p:.3f} v_bl {b:.2f} rms {rms_brute:.3f}")
if fit["recht_ipson_rms"] > rms_brute * (1 + 1e-3) + 1e-9:
    problems.append(f"hvi's fit (rms {fit['recht_ipson_rms']}) is worse than a brute-force search ({rms_brute})")
if abs(fit["recht_ipson_v_bl"] - b) > 1.0:
    problems.append(f"hvi's v_bl {fit['recht_ipson_v_bl']} differs from the brute-force {b}")
for message in problems:
    print("FAIL:", message)
sys.exit(1 if problems else 0)
PYTHON

# ---- 3. resumable
cp v50/v50.csv first.csv
"$HVI" v50 plate.toml --low 100 --high 600 --tolerance 250 --also 450,800 "${V50[@]}" --out v50 >again.log 2>&1 ||
  fail "the repeated hvi v50 failed"
[[ $(grep -c "finished before, kept" again.log) == 5 ]] || { fail "the repeated hvi v50 did not keep its 5 shots"; cat again.log; }
cmp -s first.csv v50/v50.csv || fail "the repeated hvi v50 wrote another v50.csv"

# ---- 4. bad input
expect_exit() {  # name code message command...
  local name=$1 want=$2 message=$3 code=0
  shift 3
  timeout 120 "$@" >"$name.log" 2>&1 || code=$?
  if ((code != want)) || ! grep -qF -- "$message" "$name.log"; then
    fail "$name: exit $code (expected $want and '$message')"; cat "$name.log"
  fi
}
expect_exit low_perforates 1 "'--low': the shot at 600 m/s perforates: lower --low" \
  "$HVI" v50 plate.toml --low 600 --high 800 "${V50[@]}" --out v50
expect_exit no_speed 2 "hvi v50 varies the impact speed through {speed} in a --set value" \
  "$HVI" v50 plate.toml --low 100 --high 600 --out bad
expect_exit no_high 2 "'--high': is required" "$HVI" v50 plate.toml --low 100 "${V50[@]}" --out bad
grep -v '^\[metrics\]\|^impactor\|^target' plate.toml >no_metrics.toml
expect_exit no_metrics 2 "'perforated': missing: hvi v50 needs the deck's [metrics] impactor and target" \
  "$HVI" v50 no_metrics.toml --low 100 --high 600 "${V50[@]}" --max-steps 5 --out bad

((failures == 0)) && echo "v50: all checks passed"
exit $((failures > 0))
