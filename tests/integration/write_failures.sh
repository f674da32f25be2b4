#!/usr/bin/env bash
# An output file that cannot be written stops the run cleanly with a message naming it, on 1 and 2
# ranks (issue 17, "Faults"; docs/output.md "When a file cannot be written"): each file of a run in
# turn is a link to /dev/full (every write fails with "No space left on device"):
#   history.csv, output_000000.h5, the checkpoint's .tmp, output.xdmf's .tmp, metrics.csv: exit 5
#   within 60 s (no hang, no crash), the message names the file;
#   run.log: the run finishes (exit 0), says once that run.log cannot be written, and history.csv
#   has every row;
# and an output folder that cannot be created (inside a regular file): exit 2 naming it.
# Usage (tests/CMakeLists.txt): bash write_failures.sh HVI_EXE SOURCE_DIR WORK_DIR MPIEXEC
set -u
HVI=${1:?usage: write_failures.sh HVI_EXE SOURCE_DIR WORK_DIR MPIEXEC}
SRC=${2:?source dir}
WORK=${3:?work dir}
MPIEXEC=${4:?mpiexec}
rm -rf "$WORK" && mkdir -p "$WORK" && cd "$WORK" || exit 1
[[ -c /dev/full ]] || { echo "FAIL: no /dev/full on this machine"; exit 1; }
source "$SRC/tests/support/integration.sh"

steel_block 6 >block.toml

for ranks in 1 2; do
  for file in history.csv output_000000.h5 checkpoint_000000004.h5.tmp output.xdmf.tmp metrics.csv run.log; do
    out=out_${file}_np$ranks
    mkdir -p "$out" && ln -s /dev/full "$out/$file"
    code=0
    timeout 60 "$MPIEXEC" --oversubscribe -n "$ranks" "$HVI" run block.toml --out "$out" --max-steps 4 \
      >"$out.log" 2>&1 || code=$?
    if [[ $file == run.log ]]; then
      ((code == 0)) || fail "$file on $ranks ranks: exit code $code, not 0"
      (($(grep -c "warning: cannot write run.log (No space left on device)" "$out.log") == 1)) ||
        fail "$file on $ranks ranks: does not say once that run.log cannot be written"
      (($(wc -l <"$out/history.csv") == 6)) || fail "$file on $ranks ranks: history.csv does not hold the 5 rows"
    else
      ((code == 5)) || fail "$file on $ranks ranks: exit code $code, not 5"
      grep -q "error: .*$out/$file" "$out.log" || fail "$file on $ranks ranks: the message does not name $out/$file"
    fi
    echo "   $file on $ranks ranks: exit $code: $(grep -m1 -E "error:|warning: cannot" "$out.log" | cut -c1-150)"
  done
done

touch not_a_folder
code=0
"$HVI" run block.toml --out not_a_folder/out --max-steps 4 >folder.log 2>&1 || code=$?
((code == 2)) || fail "an output folder inside a file: exit code $code, not 2"
grep -q "cannot create output folder not_a_folder/out" folder.log || fail "an output folder inside a file: not named"

finish "files that cannot be written stop the run cleanly"
