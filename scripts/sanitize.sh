#!/usr/bin/env bash
# Builds hvi and its tests with AddressSanitizer and UndefinedBehaviorSanitizer (HVI_SANITIZE) in
# build-sanitize/ and runs ctest there; extra arguments go to ctest (e.g. -L unit, -L np2, -R fem).
# scripts/test.sh runs the unit tests and the MPI tests on 2 ranks here (-L 'unit|sanitized': all
# but those that declare "// sanitized: no", tests/CMakeLists.txt).
# Leak reports are off: Open MPI and PETSc keep allocations until exit by design. A sanitizer report
# fails its test (no recovery).
#
# The build is -O2 with line tables (-g1): a sanitizer report names file and line, the tests run
# 2-4 times slower than in Release (-O1: up to 15 times), and the build
# takes about 7 minutes on 2 cores, as a unity build of the library (CMAKE_UNITY_BUILD; the unit
# tests opt out, tests/CMakeLists.txt).
#
# Usage: scripts/sanitize.sh [CTEST OPTIONS...]      (env BUILD: the build folder, default build-sanitize)
set -uo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${BUILD:-$root/build-sanitize}
mkdir -p "$build" || exit 1
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -g1" \
  -DHVI_SANITIZE=ON -DHVI_NATIVE=OFF -DCMAKE_UNITY_BUILD=ON -DCMAKE_UNITY_BUILD_BATCH_SIZE=16 -DBUILD_SHARED_LIBS=ON \
  >"$build/configure.log" 2>&1 ||
  { tail -30 "$build/configure.log"; exit 1; }
# The executable and the tests, not the benchmarks.
targets=(hvi hvi_unit_tests)
# SANITIZED_ONLY=1 (scripts/test.sh): not the MPI tests that declare "// sanitized: no".
for source in "$root"/tests/mpi/*.cpp; do
  [[ ${SANITIZED_ONLY:-0} == 1 ]] && grep -q '^// sanitized: no' "$source" && continue
  targets+=("mpi_$(basename "$source" .cpp)")
done
cmake --build "$build" -j "$(nproc)" --target "${targets[@]}" >"$build/build.log" 2>&1 ||
  { grep -m 20 -A 5 "error" "$build/build.log"; tail -5 "$build/build.log"; exit 1; }
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
export ASAN_OPTIONS=detect_leaks=0:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
cd "$build" && ctest --output-on-failure --parallel "$(nproc)" "$@"
