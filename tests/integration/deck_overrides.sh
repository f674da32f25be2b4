#!/usr/bin/env bash
# --set PATH=VALUE on the command line (docs/deck.md "Changing a deck from the command line"), on
# 2 ranks, with an elastic steel block (8 mm, 1 mm spacing) drifting towards +z:
#   1. `--set run.end_time=2e-6 --set 'body.block.velocity=[0, 0, 30]'` runs the deck as if it had
#      those values: the run ends at 2 us and the block moves at 30 m/s (history.csv: its velocity
#      and z momentum = m v); `hvi check` reports the same end time;
#   2. the run is the same, to the bit, as the deck edited by hand to those values (the history's
#      rows compared as text);
#   3. a restart takes the run's --set options: with them and a later `--set run.end_time=4e-6` it
#      continues to 4 us; without the velocity override it is refused with exit 2, a message naming
#      --set and the options the checkpoint's run had, and no output written;
#   4. a bad override exits 2 on both ranks, with the option named: an unknown body, a value that is
#      not TOML, an unknown key (did-you-mean), --set given to hvi fragments.
# About 10 s.
# Usage (tests/CMakeLists.txt): bash deck_overrides.sh HVI_EXE SOURCE_DIR WORK_DIR MPIEXEC
# processors: 2
set -u
HVI=${1:?usage: deck_overrides.sh HVI_EXE SOURCE_DIR WORK_DIR MPIEXEC}
WORK=${3:?work dir}
MPIEXEC=${4:?mpiexec}
PYTHON=/usr/bin/python3
rm -rf "$WORK" && mkdir -p "$WORK" && cd "$WORK" || exit 1
failures=0
fail() {
  echo "FAIL: $*"
  failures=$((failures + 1))
}

cat >block.toml <<'DECK'
[run]
end_time = 1e-6
[output]
interval = 1e-6
history_interval = 0.5e-6
[[material]]
name = "steel"
include = "materials/steel_elastic.toml"
[[body]]
name = "block"
material = "steel"
spacing = 1e-3
shape = { kind = "box", min = [0, 0, 0], max = [8e-3, 8e-3, 8e-3] }
velocity = [0, 0, 1]
DECK
sed -e 's/^end_time = 1e-6/end_time = 2e-6/; s/^velocity = \[0, 0, 1\]/velocity = [0, 0, 30]/' block.toml >edited.toml
SET=(--set run.end_time=2e-6 --set 'body.block.velocity=[0, 0, 30]')

# ---- 1. the overrides take effect
if ! "$MPIEXEC" -n 2 "$HVI" run block.toml "${SET[@]}" --out set >set.log 2>&1; then
  fail "hvi run with --set exited with an error"; tail -n 20 set.log
fi
"$PYTHON" - set/history.csv <<'PYTHON' || failures=$((failures + 1))
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
last = rows[-1]
problems = []
if abs(float(last["time"]) - 2e-6) > 1e-12:
    problems.append(f"the run ended at {last['time']} s, not at --set run.end_time = 2e-6")
if abs(float(rows[0]["velocity_block_z"]) - 30) > 1e-9:
    problems.append(f"the block starts at {rows[0]['velocity_block_z']} m/s, not at the --set 30 m/s")
mass = float(last["mass"])
if abs(float(rows[0]["momentum_z"]) - 30 * mass) > 1e-9 * 30 * mass:
    problems.append(f"momentum_z {rows[0]['momentum_z']} is not m v = {30 * mass}")
for p in problems:
    print("FAIL:", p)
print(f"--set: the run ends at {last['time']} s with the block at {rows[0]['velocity_block_z']} m/s")
sys.exit(1 if problems else 0)
PYTHON
if ! "$HVI" check block.toml "${SET[@]}" 2>&1 | grep -q "to end_time 2.000e-06 s"; then
  fail "hvi check with --set run.end_time=2e-6 does not report that end time"
fi

# ---- 2. the same bits as the deck edited by hand
"$MPIEXEC" -n 2 "$HVI" run edited.toml --out edited >edited.log 2>&1 || fail "the edited deck's run failed"
if ! cmp -s <(cut -d, -f1- set/history.csv) <(cut -d, -f1- edited/history.csv); then
  fail "the run with --set and the deck edited by hand differ:"; diff set/history.csv edited/history.csv | head -5
else
  echo "--set: history.csv is the edited deck's, row for row ($(wc -l <set/history.csv) lines)"
fi

# ---- 3. restarts
checkpoint=$(ls set/checkpoint_*.h5 | tail -n 1)
if ! "$MPIEXEC" -n 2 "$HVI" run block.toml "${SET[@]}" --set run.end_time=4e-6 --restart "$checkpoint" --out set \
  >restart.log 2>&1; then
  fail "the restart with the run's --set options and a later end time failed"; tail -n 20 restart.log
else
  last_time=$(tail -n 1 set/history.csv | cut -d, -f1)
  "$PYTHON" -c "import sys; sys.exit(0 if abs(float('$last_time') - 4e-6) < 1e-12 else 1)" ||
    fail "the restart ended at $last_time s, not at 4e-6"
fi
code=0
"$MPIEXEC" -n 2 "$HVI" run block.toml --set run.end_time=4e-6 --restart "$checkpoint" --out refused >refused.log 2>&1 ||
  code=$?
if ((code != 2)) || ! grep -q "started with --set body.block.velocity=\[0, 0, 30\], this restart has no --set" refused.log; then
  fail "a restart without the run's --set body.block.velocity: exit $code (expected 2 and a message naming --set)"
  tail -n 5 refused.log
fi
[[ -e refused/history.csv ]] && fail "the refused restart wrote refused/history.csv"

# ---- 4. bad overrides
expect_refusal() {  # name message hvi-arguments...
  local name=$1 message=$2 code=0
  shift 2
  timeout 60 "$MPIEXEC" -n 2 "$HVI" "$@" >"$name.log" 2>&1 || code=$?
  if ((code != 2)) || ! grep -qF -- "$message" "$name.log"; then
    fail "$name: exit $code (expected 2 and '$message')"; tail -n 5 "$name.log"
  fi
}
expect_refusal no_body "--set body.bloc.velocity: error: 'body.bloc.velocity': the deck has no [[body]] named 'bloc' (it has: block)" \
  run block.toml --set 'body.bloc.velocity=[0, 0, 1]' --out bad
expect_refusal not_toml "--set run.end_time: error: 'run.end_time': the value is not TOML" \
  run block.toml --set run.end_time=soon --out bad
expect_refusal unknown_key "--set: error: 'run.end_tme': unknown key 'end_tme' in [run]; did you mean 'end_time'?" \
  check block.toml --set run.end_tme=2e-6
expect_refusal not_here "command line: error: '--set': only applies to hvi run and hvi check" \
  fragments set/output_000001.h5 --set run.end_time=1
[[ -e bad ]] && fail "a refused run wrote its output folder"

((failures == 0)) && echo "deck_overrides: all checks passed"
exit $((failures > 0))
