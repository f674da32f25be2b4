#!/usr/bin/env bash
# hvi sweep (docs/sweep.md) on tests/data/decks/perforation_fem.toml (a blunt steel cylinder on a
# clamped 2 mm aluminium plate, FE), 3 us runs:
#   1. --vary speed=200:400:200 (a variable: the impact velocity [0, 0, -{speed}]) x
#      --vary body.plate.spacing=0.4e-3,0.5e-3: four cases, in that order, each ending with exit 0;
#      sweep.csv has one row per case with the varied values and every metric of its metrics.csv;
#      each case's projectile starts at -speed (its history.csv); scripts/plot_sweep.py draws the
#      residual velocity against the speed, one line per spacing;
#   2. a case is the run `hvi run --set ...` with the same options would be: its metrics.csv is
#      byte for byte that of the direct run, and with --ranks 2 (each case on 2 MPI ranks) the same
#      again (FE runs give the same bits on any rank count);
#   3. resumable: the same sweep again runs nothing and writes the same sweep.csv; a case whose
#      record is removed runs again, alone;
#   4. a case that fails (a negative spacing: exit 2) is recorded with its exit code and no metrics,
#      the others still run, and the sweep exits 1;
#   5. bad input exits 2 with a message: hvi sweep under mpirun, no --vary, a bad range.
# About 40 s.
# Usage (tests/CMakeLists.txt): bash sweep.sh HVI_EXE SOURCE_DIR WORK_DIR MPIEXEC
# processors: 2
set -u
HVI=${1:?usage: sweep.sh HVI_EXE SOURCE_DIR WORK_DIR MPIEXEC}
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
sed -e 's/SPEED/100/; s/END/3e-6/' "$SRC/tests/data/decks/perforation_fem.toml" >plate.toml
VARY=(--vary speed=200:400:200 --set 'body.projectile.velocity=[0, 0, -{speed}]' --vary body.plate.spacing=0.4e-3,0.5e-3)
export HVI_MPIEXEC=$MPIEXEC

# ---- 1. four cases
if ! "$HVI" sweep plate.toml "${VARY[@]}" --out sweep >sweep.log 2>&1; then
  fail "hvi sweep exited with an error"; cat sweep.log
fi
"$PYTHON" - <<'PYTHON' || failures=$((failures + 1))
import csv, sys
rows = list(csv.DictReader(open("sweep/sweep.csv")))
problems = []
expected = [("200", "0.4e-3"), ("200", "0.5e-3"), ("400", "0.4e-3"), ("400", "0.5e-3")]
got = [(r["speed"], r["body.plate.spacing"]) for r in rows]
if got != expected:
    problems.append(f"sweep.csv cases {got}, expected {expected}")
for k, row in enumerate(rows, 1):
    if row["exit_code"] != "0":
        problems.append(f"case {k} exit code {row['exit_code']}")
    metrics = {r["metric"]: r["value"] for r in csv.DictReader(open(f"sweep/case_{k:03d}/metrics.csv"))}
    for name, value in metrics.items():
        if row.get(name) != value:
            problems.append(f"case {k}: sweep.csv {name} = {row.get(name)}, its metrics.csv {value}")
    first = next(csv.DictReader(open(f"sweep/case_{k:03d}/history.csv")))
    if float(first["velocity_projectile_z"]) != -float(row["speed"]):
        problems.append(f"case {k}: the projectile starts at {first['velocity_projectile_z']} m/s, not -{row['speed']}")
for p in problems:
    print("FAIL:", p)
print(f"sweep: {len(rows)} cases, {len(rows[0]) - 4 if rows else 0} metrics each")
sys.exit(1 if problems else 0)
PYTHON

# scripts/plot_sweep.py draws it: one line per plate spacing, the residual velocity in m/s.
if ! "$PYTHON" "$SRC/scripts/plot_sweep.py" sweep/sweep.csv --x speed --y residual_velocity --by body.plate.spacing \
  >plot.log 2>&1 || [[ $(grep -c "^plot_sweep.py: body.plate.spacing = 0.[45]e-3: (200, .*), (400, .*)$" plot.log) != 2 ]] ||
  [[ ! -s sweep/sweep_residual_velocity.png ]]; then
  fail "plot_sweep.py did not draw the two spacings' residual velocities:"; cat plot.log
fi

# ---- 2. a case is its direct run, on 1 and on 2 ranks
"$HVI" run plate.toml --set 'body.projectile.velocity=[0, 0, -200]' --set body.plate.spacing=0.5e-3 --out direct \
  >direct.log 2>&1 || fail "the direct run failed"
cmp -s direct/metrics.csv sweep/case_002/metrics.csv || fail "case 2's metrics.csv differs from the direct run's"
if ! "$HVI" sweep plate.toml --vary speed=200 --set 'body.projectile.velocity=[0, 0, -{speed}]' \
  --vary body.plate.spacing=0.5e-3 --ranks 2 --out two_ranks >two_ranks.log 2>&1; then
  fail "hvi sweep --ranks 2 failed"; cat two_ranks.log
fi
cmp -s direct/metrics.csv two_ranks/case_001/metrics.csv || fail "the 2-rank case's metrics.csv differs from the 1-rank run's"

# ---- 3. resumable
cp sweep/sweep.csv first_sweep.csv
"$HVI" sweep plate.toml "${VARY[@]}" --out sweep >again.log 2>&1 || fail "the repeated sweep failed"
kept=$(grep -c "finished before, kept" again.log)
((kept == 4)) || { fail "the repeated sweep kept $kept of 4 cases"; cat again.log; }
cmp -s first_sweep.csv sweep/sweep.csv || fail "the repeated sweep wrote another sweep.csv"
rm sweep/case_003/sweep_case.txt
"$HVI" sweep plate.toml "${VARY[@]}" --out sweep >resumed.log 2>&1 || fail "the resumed sweep failed"
if [[ $(grep -c "finished before, kept" resumed.log) != 3 ]] || ! grep -q "case_003 .*: running, done" resumed.log; then
  fail "after removing case 3's record, the sweep did not run case 3 alone:"; cat resumed.log
fi

# ---- 4. a failing case
code=0
"$HVI" sweep plate.toml --vary body.plate.spacing=0.5e-3,-1 --out failing >failing.log 2>&1 || code=$?
((code == 1)) || fail "a sweep with a failing case exited with $code, expected 1"
grep -q "case_002 (body.plate.spacing = -1): running, failed with exit code 2" failing.log ||
  { fail "the failing case is not reported"; cat failing.log; }
"$PYTHON" - <<'PYTHON' || failures=$((failures + 1))
import csv, sys
rows = list(csv.DictReader(open("failing/sweep.csv")))
ok = [r["exit_code"] for r in rows] == ["0", "2"] and rows[1]["perforated"] == "" and rows[0]["perforated"] != ""
if not ok:
    print("FAIL: failing/sweep.csv:", rows)
sys.exit(0 if ok else 1)
PYTHON

# ---- 5. bad input
expect_refusal() {  # name message command...
  local name=$1 message=$2 code=0
  shift 2
  timeout 60 "$@" >"$name.log" 2>&1 || code=$?
  if ((code != 2)) || ! grep -qF -- "$message" "$name.log"; then
    fail "$name: exit $code (expected 2 and '$message')"; cat "$name.log"
  fi
}
expect_refusal under_mpirun "run hvi sweep without mpirun" "$MPIEXEC" -n 1 "$HVI" sweep plate.toml --vary run.end_time=1e-6
expect_refusal no_vary "'--vary': hvi sweep needs at least one --vary" "$HVI" sweep plate.toml
expect_refusal bad_range "'--vary': the STEP must lead from START to STOP (in 'run.end_time=2e-6:1e-6:1e-6')" \
  "$HVI" sweep plate.toml --vary run.end_time=2e-6:1e-6:1e-6
expect_refusal no_deck "missing.toml: error: cannot read deck file" "$HVI" sweep missing.toml --vary run.end_time=1e-6

((failures == 0)) && echo "sweep: all checks passed"
exit $((failures > 0))
