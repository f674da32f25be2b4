#!/usr/bin/env bash
# Every example deck in decks/ still works (docs/design.md "Code style": examples are documentation and are run):
# each decks/*.toml opens with a header comment, passes `hvi check`, and runs 5 steps on 2 ranks
# with exit code 0, writing the docs/output.md files: output.xdmf, output_000000.h5 (start),
# output_000001.h5 (end), history.csv (header + rows up to step 5), run.log (ending "done: 5 steps")
# and the end-of-run checkpoint_000000005.h5; output.xdmf takes the particle or node positions of
# both output files.
#
# Usage (tests/CMakeLists.txt): bash example_decks.sh HVI_EXE SOURCE_DIR WORK_DIR MPIEXEC
set -u
HVI=${1:?usage: example_decks.sh HVI_EXE SOURCE_DIR WORK_DIR MPIEXEC}
SRC=${2:?source dir}
WORK=${3:?work dir}
MPIEXEC=${4:?mpiexec}
STEPS=5

rm -rf "$WORK" && mkdir -p "$WORK" && cd "$WORK" || exit 1
failures=0
fail() {
  echo "FAIL: $*"
  failures=$((failures + 1))
}

shopt -s nullglob
decks=("$SRC"/decks/*.toml)
((${#decks[@]} > 0)) || fail "no decks in $SRC/decks"

for deck in "${decks[@]}"; do
  name=$(basename "$deck" .toml)
  out="$WORK/$name"
  echo "== $name"
  [[ $(head -c 1 "$deck") == "#" ]] || fail "$name: the deck does not open with a header comment (docs/design.md, Code style)"

  code=0
  timeout 300 "$HVI" check "$deck" >"$name.check.log" 2>&1 || code=$?
  if ((code != 0)); then
    fail "$name: hvi check exited with $code"
    sed 's/^/    /' "$name.check.log"
  fi

  code=0
  SECONDS=0
  timeout 600 "$MPIEXEC" --oversubscribe -n 2 "$HVI" run "$deck" --max-steps $STEPS --out "$out" \
    >"$name.run.log" 2>&1 || code=$?
  echo "   hvi run: exit code $code after ${SECONDS}s"
  if ((code != 0)); then
    fail "$name: hvi run --max-steps $STEPS on 2 ranks exited with $code"
    sed 's/^/    /' "$name.run.log"
    continue
  fi

  checkpoint=$(printf 'checkpoint_%09d.h5' $STEPS)
  for file in output.xdmf output_000000.h5 output_000001.h5 history.csv run.log "$checkpoint"; do
    [[ -s $out/$file ]] || fail "$name: $out/$file is missing or empty"
  done
  leftovers=("$out"/*.tmp)
  ((${#leftovers[@]} == 0)) || fail "$name: temporary files left in $out: ${leftovers[*]}"

  if [[ -f $out/history.csv ]]; then
    header=$(head -n 1 "$out/history.csv")
    [[ $header == time,step,dt,kinetic_energy,* ]] || fail "$name: history.csv header is '$header'"
    last_step=$(tail -n 1 "$out/history.csv" | cut -d, -f2)
    [[ $last_step == "$STEPS" ]] || fail "$name: the last history.csv row is at step '$last_step', expected $STEPS"
  fi
  if [[ -f $out/run.log ]]; then
    grep -q "^done: $STEPS steps" "$out/run.log" || fail "$name: run.log has no 'done: $STEPS steps' line"
  fi
  if [[ -f $out/output.xdmf ]]; then
    for file in output_000000.h5 output_000001.h5; do
      grep -q -E ">$file:/(particles/position|mesh/node_position)<" "$out/output.xdmf" ||
        fail "$name: output.xdmf does not reference $file"
    done
  fi
done

echo "example_decks: ${#decks[@]} decks, $failures failures"
((failures == 0))
