#!/usr/bin/env bash
# Fuzzes hvi's parsers (docs/reliability.md "Fuzzing"): builds tests/fuzz with clang (libFuzzer,
# AddressSanitizer, UndefinedBehaviorSanitizer) and runs each target for SECONDS (default 60) from
# a seed corpus of the decks, material files, meshes and point clouds in the repository. An input that crashes,
# trips a sanitizer, throws anything but hvi::InputError or runs over 10 s is a finding: libFuzzer
# stops, saves it as OUT/<target>/crash-* (or timeout-*), and this script exits with 1.
# Needs: clang, libclang-rt-14-dev (Debian), Open MPI headers.
#
# SEED (default: a new one each run) fixes libFuzzer's random sequence: CI uses one, so that what it
# finds a local run with that seed finds too; runs without it explore further.
#
# TARGETS (default: deck material_file mesh_gmsh mesh_lsdyna keyword_deck points_csv) picks the
# targets (keyword_deck: hvi convert's reader and deck writer). The
# HDF5 reader of hvi fragments, points_h5, is not among the defaults: it finds memory errors inside
# Debian 12's libhdf5 1.10.8 within seconds (docs/reliability.md "Fuzzing"), which hvi cannot fix;
# run it with TARGETS=points_h5.
#
# Usage: scripts/fuzz.sh [SECONDS]        (OUT: out/fuzz; BUILD: build-fuzz; SEED; TARGETS)
set -uo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
seconds=${1:-60}
build=${BUILD:-$root/build-fuzz}
out=${OUT:-$root/out/fuzz}
mkdir -p "$out" && out=$(cd "$out" && pwd) || exit 1  # absolute: each target runs in its own folder
cmake -S "$root/tests/fuzz" -B "$build" -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null ||
  exit 1
targets=(${TARGETS:-deck material_file mesh_gmsh mesh_lsdyna keyword_deck points_csv})
cmake --build "$build" -j "$(nproc)" --target "${targets[@]/#/fuzz_}" >/dev/null ||
  { cmake --build "$build" --target "${targets[@]/#/fuzz_}" 2>&1 | tail -20; exit 1; }

# seeds TARGET FILE...: the target's corpus folder, seeded once.
seeds() {
  local dir=$out/$1
  shift
  mkdir -p "$dir/corpus"
  cp -n "$@" "$dir/corpus/" 2>/dev/null
  echo "$dir"
}
declare -A corpus
corpus[deck]=$(seeds deck "$root"/decks/*.toml "$root"/tests/fuzz/seeds/*.toml)
corpus[material_file]=$(seeds material_file "$root"/decks/materials/*.toml "$root"/tests/fuzz/seeds/*.toml)
corpus[mesh_gmsh]=$(seeds mesh_gmsh "$root"/tests/data/meshes/*.msh)
corpus[mesh_lsdyna]=$(seeds mesh_lsdyna "$root"/tests/data/meshes/*.k)
corpus[keyword_deck]=$(seeds keyword_deck "$root"/tests/fuzz/seeds/keywords/*.k "$root"/tests/data/meshes/*.k)
corpus[points_csv]=$(seeds points_csv "$root"/tests/fuzz/seeds/points/*.csv)
corpus[points_h5]=$(seeds points_h5 "$root"/tests/fuzz/seeds/points/*.h5)

status=0
for target in "${targets[@]}"; do
  dir=${corpus[$target]}
  max_len=16384
  [[ $target == points_h5 ]] && max_len=65536  # the seed, a field output of 26 particles, is 16 kB
  log=$dir/fuzz.log
  # The deck target resolves includes against the repository's decks/ as hvi does.
  (cd "$dir" && ASAN_OPTIONS=detect_leaks=0 "$build/fuzz_$target" -max_total_time="$seconds" -timeout=10 -seed="${SEED:-0}" \
    -max_len=$max_len -print_final_stats=1 corpus >"$log" 2>&1)
  code=$?
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log")
  if ((code != 0)); then
    status=1
    echo "fuzz_$target: FINDING after ${runs:-?} runs (exit $code): $(ls "$dir" | grep -E '^(crash|timeout|leak|oom)-' | head -1)"
    grep -m3 -E "ERROR|runtime error|terminate called|what\(\)" "$log" | sed 's/^/  /'
  else
    echo "fuzz_$target: ${runs:-?} runs in ${seconds} s, corpus $(ls "$dir/corpus" | wc -l) inputs, no finding"
  fi
done
exit $status
