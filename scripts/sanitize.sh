#!/usr/bin/env bash
# Builds hvi and its tests with AddressSanitizer and UndefinedBehaviorSanitizer (HVI_SANITIZE) in
# build-sanitize/ and runs ctest there; extra arguments go to ctest (e.g. -L unit, -L mpi, -R fem).
# Leak reports are off: Open MPI and PETSc keep allocations until exit by design. A sanitizer report
# fails its test (no recovery).
#
# Usage: scripts/sanitize.sh [CTEST OPTIONS...]      (BUILD: build-sanitize)
set -uo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${BUILD:-$root/build-sanitize}
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DHVI_SANITIZE=ON -DHVI_NATIVE=OFF >/dev/null || exit 1
cmake --build "$build" -j "$(nproc)" >"$build/build.log" 2>&1 || { tail -30 "$build/build.log"; exit 1; }
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
export ASAN_OPTIONS=detect_leaks=0:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
cd "$build" && ctest --output-on-failure --parallel "$(nproc)" "$@"
