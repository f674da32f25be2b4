#!/usr/bin/env bash
# One rank failing alone, and kill -9 while a checkpoint is written, stop the job without a hang
# and leave a checkpoint that restarts exactly (issue 17, "Faults"; docs/design.md "Faults"):
#   - NaN on rank 1 of 2 (HVI_INJECT_FAULT=nan:1:25, as an unstable update would): every rank
#     stops within 60 s with exit 3, run.log names the error and the last good checkpoint, and the
#     run restarted from that checkpoint ends with the history row of an uninterrupted run;
#   - the same on 1 rank;
#   - an exception on rank 1 of 2 (throw:1:25, as an allocation failure would): every rank stops
#     within 60 s with a non-zero exit code, run.log and stderr say which rank failed and why, and
#     the last checkpoint restarts exactly. The deck has no checkpoint interval but a wall-clock
#     one ([checkpoint] wall_interval, here shorter than a step): its last checkpoint is that of
#     step 25, the step the exception came in;
#   - kill -9 of one rank, and of the whole job, while a checkpoint is being written (its .tmp
#     exists): the newest complete checkpoint restarts exactly, the half-written one is never
#     taken for a checkpoint.
# Usage (tests/CMakeLists.txt): bash faults.sh HVI_EXE SOURCE_DIR WORK_DIR MPIEXEC
set -u
HVI=${1:?usage: faults.sh HVI_EXE SOURCE_DIR WORK_DIR MPIEXEC}
SRC=${2:?source dir}
WORK=${3:?work dir}
MPIEXEC=${4:?mpiexec}
rm -rf "$WORK" && mkdir -p "$WORK" && cd "$WORK" || exit 1
source "$SRC/tests/support/integration.sh"

# The block with a checkpoint every step (the newest kept).
steel_block 8 "[checkpoint]" "interval = 1e-12" "keep = 1" >small.toml
steel_block 40 "[checkpoint]" "interval = 1e-12" "keep = 1" >large.toml
steel_block 8 "[checkpoint]" "wall_interval = 1e-9" "keep = 1" >wall_clock.toml

# reference DECK RANKS STEP: the last history row of an uninterrupted run to STEP.
reference() {
  local out=ref_${1%.toml}_np$2_$3
  [[ -f $out/history.csv ]] ||
    "$MPIEXEC" --oversubscribe -n "$2" "$HVI" run "$1" --out "$out" --max-steps "$3" >"$out.log" 2>&1 ||
    fail "the uninterrupted run of $1 to step $3 on $2 ranks failed"
  tail -n 1 "$out/history.csv"
}

# expect_exact_restart LABEL DECK RANKS CHECKPOINT: restarts CHECKPOINT to 5 steps past it and
# compares the last history row with the uninterrupted run's.
expect_exact_restart() {
  local label=$1 deck=$2 ranks=$3 checkpoint=$4
  local step=${checkpoint##*checkpoint_}
  step=$((10#${step%.h5}))
  local until=$((step + 5)) out=restart_${label// /_}
  "$MPIEXEC" --oversubscribe -n "$ranks" "$HVI" run "$deck" --out "$out" --restart "$checkpoint" \
    --max-steps "$until" >"$out.log" 2>&1 || { fail "$label: the restart from $checkpoint failed"; cat "$out.log"; return; }
  [[ $(tail -n 1 "$out/history.csv") == "$(reference "$deck" "$ranks" "$until")" ]] ||
    fail "$label: the restart from $checkpoint does not end with the uninterrupted run's history row at step $until"
}

# run_with_fault LABEL RANKS FAULT EXPECTED_CODE [DECK]: DECK (small.toml) to step 40 with
# HVI_INJECT_FAULT=FAULT.
run_with_fault() {
  local label=$1 ranks=$2 fault=$3 expected=$4 deck=${5:-small.toml} out=out_${1// /_} code=0
  local start=$SECONDS
  HVI_INJECT_FAULT=$fault timeout 60 "$MPIEXEC" --oversubscribe -n "$ranks" "$HVI" run "$deck" --out "$out" \
    --max-steps 40 >"$out.log" 2>&1 || code=$?
  ((code != 124)) || { fail "$label: the ranks did not stop within 60 s"; return; }
  if [[ $expected == nonzero ]]; then
    ((code != 0)) || fail "$label: exit code 0"
  else
    ((code == expected)) || fail "$label: exit code $code, not $expected"
  fi
  echo "   $label: stopped with exit code $code after $((SECONDS - start)) s"
}

for ranks in 2 1; do
  label="nan on the last of $ranks ranks"
  run_with_fault "$label" "$ranks" "nan:$((ranks - 1)):25" 3
  log=out_${label// /_}/run.log
  grep -q "^error: non-positive or non-finite density/energy at step 25" "$log" || fail "$label: run.log does not name the failure"
  good=$(sed -n 's/^the last good state is in \([^ ]*\) .*/\1/p' "$log")
  [[ -n $good && -f $good ]] || { fail "$label: run.log names no last good checkpoint that exists"; continue; }
  [[ -f out_${label// /_}/checkpoint_000000025_failed.h5 ]] || fail "$label: no emergency checkpoint of the failing state"
  expect_exact_restart "$label" small.toml "$ranks" "$good"
done

label="exception on rank 1 of 2"
run_with_fault "$label" 2 "throw:1:25" nonzero wall_clock.toml
out=out_${label// /_}
for where in "$out.log" "$out/run.log"; do
  grep -q "hvi: error on rank 1: injected fault (HVI_INJECT_FAULT) at step 25 (stopping every rank" "$where" ||
    fail "$label: $where does not say which rank failed and why"
done
newest=$(ls "$out"/checkpoint_*.h5 | tail -n 1)
[[ $newest == "$out/checkpoint_000000025.h5" ]] ||
  fail "$label: the newest wall-clock checkpoint is ${newest:-none}, not that of step 25"
expect_exact_restart "$label" wall_clock.toml 2 "$newest"

# kill_during_checkpoint LABEL WHAT: large.toml on 2 ranks; once a checkpoint's .tmp exists, kill -9
# the last rank (WHAT = rank) or every process of the job (WHAT = job). Tried up to 5 times until
# the kill lands while the .tmp is still there (a write takes tens of milliseconds).
kill_during_checkpoint() {
  local label=$1 what=$2 attempt out job tmp pids cmdline landed=0
  shopt -s nullglob
  for attempt in 1 2 3 4 5; do
    out=out_kill_${what}_$attempt
    "$MPIEXEC" --oversubscribe -n 2 "$HVI" run large.toml --out "$out" >"$out.log" 2>&1 &
    job=$!
    # The ranks, found once the run is going; then the kill follows the .tmp without delay.
    for _ in $(seq 3000); do
      [[ -e $out/checkpoint_000000001.h5 ]] && break
      sleep 0.02
    done
    pids=()
    for proc in /proc/[0-9]*; do
      cmdline=$({ tr '\0' ' ' <"$proc/cmdline"; } 2>/dev/null) || continue
      [[ $cmdline == "$HVI run large.toml --out $out "* ]] && pids+=("${proc#/proc/}")
    done
    for _ in $(seq 20000); do
      tmp=("$out"/checkpoint_*.h5.tmp)
      ((${#tmp[@]} > 0)) && break
      sleep 0.002
    done
    if [[ $what == rank ]]; then
      kill -9 "${pids[-1]}"
    else
      kill -9 "${pids[@]}" "$job"
    fi
    wait "$job" 2>/dev/null
    tmp=("$out"/checkpoint_*.h5.tmp)
    if ((${#tmp[@]} > 0)); then
      landed=1
      break
    fi
  done
  shopt -u nullglob
  ((landed == 1)) || { fail "$label: in 5 attempts the kill never landed while a checkpoint was written"; return; }
  local newest
  newest=$(ls "$out"/checkpoint_*.h5 2>/dev/null | tail -n 1)
  [[ -n $newest ]] || { fail "$label: no complete checkpoint left"; return; }
  echo "   $label: killed (attempt $attempt) while $(basename "${tmp[0]}") was written; restarting $(basename "$newest")"
  expect_exact_restart "$label" large.toml 2 "$newest"
}
kill_during_checkpoint "kill -9 of one rank" rank
kill_during_checkpoint "kill -9 of the job" job

finish "faults stop every rank and leave a checkpoint that restarts exactly"
