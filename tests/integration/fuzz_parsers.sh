#!/usr/bin/env bash
# A short fuzz run of every parser in CI (docs/reliability.md "Fuzzing"): scripts/fuzz.sh with
# 6 s per target (deck, material file, Gmsh and LS-DYNA meshes, hvi convert's keyword reader, the CSV point clouds of
# hvi fragments), built with clang, libFuzzer,
# AddressSanitizer and UndefinedBehaviorSanitizer. Fails on any finding: a crash, a sanitizer
# report, an exception other than hvi::InputError, or an input that takes over 10 s. Longer runs:
# scripts/fuzz.sh SECONDS.
# The targets run one after another, each on one core.
# processors: 1
# Usage (tests/CMakeLists.txt): bash fuzz_parsers.sh HVI_EXE SOURCE_DIR WORK_DIR MPIEXEC
set -u
SRC=${2:?usage: fuzz_parsers.sh HVI_EXE SOURCE_DIR WORK_DIR MPIEXEC}
WORK=${3:?work dir}
rm -rf "$WORK" && mkdir -p "$WORK" || exit 1
# A fixed seed: a finding here is one `SEED=1 scripts/fuzz.sh 6` reproduces.
BUILD=$WORK/build OUT=$WORK/out SEED=1 "$SRC/scripts/fuzz.sh" 6
