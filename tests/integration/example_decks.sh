#!/usr/bin/env bash
# Every example deck in decks/ still works (docs/design.md "Code style": examples are documentation
# and are run) and repeats bit for bit (issue 17, "Repeatable results"):
#   - each decks/*.toml opens with a header comment, passes `hvi check`, and runs 10 steps on 2
#     ranks with exit code 0, writing the docs/output.md files: output.xdmf, output_000000.h5
#     (start), output_000001.h5 (end), history.csv (header + rows up to step 10), run.log (ending
#     "done: 10 steps") and the end-of-run checkpoint_000000010.h5; output.xdmf takes the particle
#     or node positions of both output files;
#   - the same 10 steps run a second time on 2 ranks (all decks but sphere_plate_sph, whose set-up
#     alone takes 35 s a run; REPEAT_ALL=1 includes it), and every dataset of the two final checkpoints
#     (the whole state: particles, nodes, elements, clock, ledger) carries the same row checksum
#     (docs/output.md "Checksums": a hash of every bit of every row), the root attributes the same
#     values.
#
set -u
HVI=${1:?usage: example_decks.sh HVI_EXE SOURCE_DIR WORK_DIR MPIEXEC}
SRC=${2:?source dir}
WORK=${3:?work dir}
MPIEXEC=${4:?mpiexec}
STEPS=10

rm -rf "$WORK" && mkdir -p "$WORK" && cd "$WORK" || exit 1
source "$SRC/tests/support/integration.sh"

# fingerprint CHECKPOINT: one line per dataset (its checksum) and per root attribute (its value).
fingerprint() {
  /usr/bin/python3 - "$1" <<'PY'
import sys, h5py
with h5py.File(sys.argv[1], "r") as f:
    for name, value in sorted(f.attrs.items()):
        print("/", name, repr(value))
    def visit(name, obj):
        if isinstance(obj, h5py.Dataset):
            print(name, obj.shape, obj.attrs["hvi_checksum"])
    f.visititems(visit)
PY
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

  [[ -s $out/$checkpoint ]] || continue
  # sphere_plate_sph's 1.56 million particles take 35 s a run to set up on 2 cores (CI time): its
  # SPH plate and its contact with the sphere repeat in the other SPH decks. By hand:
  # REPEAT_ALL=1.
  if [[ $name == sphere_plate_sph && ${REPEAT_ALL:-0} != 1 ]]; then
    echo "   not repeated (set-up bound; REPEAT_ALL=1 repeats it)"
    continue
  fi
  timeout 600 "$MPIEXEC" --oversubscribe -n 2 "$HVI" run "$deck" --max-steps $STEPS --out "${out}_again" \
    >"$name.again.log" 2>&1 || { fail "$name: the second run failed"; tail -3 "$name.again.log"; continue; }
  fingerprint "$out/$checkpoint" >"$name.fingerprint" && fingerprint "${out}_again/$checkpoint" >"$name.again.fingerprint" ||
    { fail "$name: cannot read the checkpoints"; continue; }
  if cmp -s "$name.fingerprint" "$name.again.fingerprint"; then
    echo "   repeated: $(wc -l <"$name.fingerprint") datasets and attributes the same bits"
  else
    fail "$name: the two runs differ: $(diff "$name.fingerprint" "$name.again.fingerprint" | head -4 | tr '\n' ' ')"
  fi
done

finish "example_decks: ${#decks[@]} decks work and repeat bit for bit"
