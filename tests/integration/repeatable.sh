#!/usr/bin/env bash
# The same run on the same rank count gives the same bits, every time, for every deck in decks/
# (issue 17, "Repeatable results"): each deck runs 20 steps twice on 2 ranks, and every dataset of
# the two final checkpoints (the whole state: particles, nodes, elements, clock, ledger) must carry
# the same row checksum (docs/output.md "Checksums": a hash of every bit of every row), and the
# root attributes the same values.
# Usage (tests/CMakeLists.txt): bash repeatable.sh HVI_EXE SOURCE_DIR WORK_DIR MPIEXEC
set -u
HVI=${1:?usage: repeatable.sh HVI_EXE SOURCE_DIR WORK_DIR MPIEXEC}
SRC=${2:?source dir}
WORK=${3:?work dir}
MPIEXEC=${4:?mpiexec}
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

for deck in "$SRC"/decks/*.toml; do
  name=$(basename "$deck" .toml)
  for run in 1 2; do
    "$MPIEXEC" --oversubscribe -n 2 "$HVI" run "$deck" --out "${name}_$run" --max-steps 20 >"${name}_$run.log" 2>&1 ||
      { fail "$name: run $run failed"; tail -3 "${name}_$run.log"; continue 2; }
    fingerprint "${name}_$run/checkpoint_000000020.h5" >"${name}_$run.fingerprint" ||
      { fail "$name: cannot read the checkpoint of run $run"; continue 2; }
  done
  if cmp -s "${name}_1.fingerprint" "${name}_2.fingerprint"; then
    echo "   $name: 20 steps twice on 2 ranks, $(wc -l <"${name}_1.fingerprint") datasets and attributes the same bits"
  else
    fail "$name: the two runs differ: $(diff "${name}_1.fingerprint" "${name}_2.fingerprint" | head -4 | tr '\n' ' ')"
  fi
done

finish "every deck repeats bit for bit"
