#!/usr/bin/env bash
# SIGTERM and SIGINT (what a batch system sends before the wall-clock limit, or Ctrl-C) stop a run
# cleanly with a checkpoint to resume from (issue 17, "Signals"), on 1 and 2 ranks:
#   - SIGTERM to the hvi ranks (as Slurm signals every task): exit code 4, run.log says "stopping on
#     SIGTERM at step N", checkpoint_N.h5 is complete (no .tmp left);
#   - the run resumed from it to step N + 100 ends with exactly the history row of an uninterrupted
#     run to step N + 100;
#   - SIGINT to mpirun (Ctrl-C; Open MPI passes it on to the ranks as SIGTERM): the ranks write
#     their checkpoint just the same (mpirun itself then exits with 1).
# Usage (tests/CMakeLists.txt): bash signal_stop.sh HVI_EXE SOURCE_DIR WORK_DIR MPIEXEC
set -u
HVI=${1:?usage: signal_stop.sh HVI_EXE SOURCE_DIR WORK_DIR MPIEXEC}
WORK=${3:?work dir}
MPIEXEC=${4:?mpiexec}
rm -rf "$WORK" && mkdir -p "$WORK" && cd "$WORK" || exit 1
failures=0
fail() {
  echo "FAIL: $*"
  failures=$((failures + 1))
}

# An elastic block drifting at 1 m/s: thousands of steps a second, far more steps than the test waits.
cat > drift.toml <<'DECK'
[run]
end_time = 1.0
[output]
history_interval = 0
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

# signal_ranks SIGNAL OUT: SIGNAL to the hvi processes running drift.toml into OUT (not to mpirun),
# found in /proc (no procps on a minimal Debian).
signal_ranks() {
  local found=0 cmdline
  for proc in /proc/[0-9]*; do
    cmdline=$(tr '\0' ' ' <"$proc/cmdline" 2>/dev/null) || continue
    if [[ $cmdline == "$HVI run drift.toml --out $2 "* ]]; then
      kill "-$1" "${proc#/proc/}" && found=1
    fi
  done
  ((found == 1))
}

# wait_for_rows FILE N: until FILE has N lines (at most 60 s).
wait_for_rows() {
  for _ in $(seq 600); do
    [[ -f $1 ]] && (($(wc -l <"$1") >= $2)) && return 0
    sleep 0.1
  done
  return 1
}

for ranks in 1 2; do
  out=out_np$ranks
  "$MPIEXEC" --oversubscribe -n "$ranks" "$HVI" run drift.toml --out "$out" >"term.np$ranks.log" 2>&1 &
  job=$!
  wait_for_rows "$out/history.csv" 200 || fail "$ranks ranks: the run did not get going"
  signal_ranks TERM "$out" || fail "$ranks ranks: no hvi rank to signal"
  code=0
  wait "$job" || code=$?
  ((code == 4)) || fail "$ranks ranks: SIGTERM to the ranks: exit code $code, not 4"
  step=$(sed -n 's/^stopping on SIGTERM at step \([0-9]*\),.*/\1/p' "$out/run.log")
  [[ -n $step ]] || { fail "$ranks ranks: run.log does not say 'stopping on SIGTERM at step N'"; continue; }
  checkpoint=$(printf '%s/checkpoint_%09d.h5' "$out" "$step")
  [[ -s $checkpoint ]] || fail "$ranks ranks: no $checkpoint"
  ls "$out"/*.tmp >/dev/null 2>&1 && fail "$ranks ranks: a half-written file was left behind"

  until=$((step + 100))
  "$MPIEXEC" --oversubscribe -n "$ranks" "$HVI" run drift.toml --out "$out" --restart "$checkpoint" \
    --max-steps "$until" >"resume.np$ranks.log" 2>&1 || fail "$ranks ranks: the resumed run failed"
  "$MPIEXEC" --oversubscribe -n "$ranks" "$HVI" run drift.toml --out "ref_np$ranks" --max-steps "$until" \
    >"ref.np$ranks.log" 2>&1 || fail "$ranks ranks: the uninterrupted run failed"
  resumed=$(tail -n 1 "$out/history.csv")
  reference=$(tail -n 1 "ref_np$ranks/history.csv")
  [[ $resumed == "$reference" ]] || fail "$ranks ranks: resumed and uninterrupted runs differ at step $until:
    $resumed
    $reference"
  echo "   $ranks ranks: stopped at step $step, resumed to step $until: $([[ $resumed == "$reference" ]] && echo same row as the uninterrupted run)"
done

# Ctrl-C on mpirun.
out=out_sigint
"$MPIEXEC" --oversubscribe -n 2 "$HVI" run drift.toml --out "$out" >sigint.log 2>&1 &
job=$!
wait_for_rows "$out/history.csv" 200 || fail "SIGINT: the run did not get going"
kill -INT "$job"
wait "$job"
grep -qE "^stopping on SIG(INT|TERM) at step" "$out/run.log" || fail "SIGINT to mpirun: run.log does not say 'stopping on ...'"
ls "$out"/checkpoint_*.h5 >/dev/null 2>&1 || fail "SIGINT to mpirun: no checkpoint"
ls "$out"/*.tmp >/dev/null 2>&1 && fail "SIGINT to mpirun: a half-written file was left behind"

if ((failures > 0)); then
  echo "$failures failure(s)"
  exit 1
fi
echo "signals stop runs with a checkpoint they resume from exactly"
