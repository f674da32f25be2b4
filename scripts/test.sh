#!/usr/bin/env bash
# Builds hvi if needed (an up-to-date build is a no-op) and runs the test suite as CI does:
#   1. the Release build (scripts/build.sh) with ctest: the unit tests, the MPI tests on 3 ranks,
#      the 2-rank variants of the MPI tests that declare "// sanitized: no" (heavy physics cases)
#      and the integration tests of the hvi executable;
#   2. the AddressSanitizer + UndefinedBehaviorSanitizer build (scripts/sanitize.sh,
#      build-sanitize/): the unit tests and every other MPI test on 2 ranks (label "sanitized").
#      A sanitizer report fails its test.
# Every MPI test declares 2 ranks among its counts; its 1-rank variant (the same checks, serial)
# runs with `scripts/test.sh -L np1`, or all of them with `scripts/test.sh -L mpi`. Both builds in
# CI's 40 minutes need this split (docs/reliability.md "Sanitizers").
# Extra arguments run only the Release ctest with them, e.g. scripts/test.sh -R integration.
# Exit code: 0 when both parts pass, else the first failing part's.
#
# Usage: scripts/test.sh [CTEST OPTIONS...]
set -uo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${HVI_BUILD_DIR:-$root/build}

"$root/scripts/build.sh" || exit $?

# Open MPI refuses to run as root without these; the MPI tests run more ranks than a small machine
# has cores.
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1

if (($#)); then
  cd "$build" && ctest --output-on-failure --parallel "$(nproc)" "$@"
  exit $?
fi

start=$SECONDS
(cd "$build" && ctest --output-on-failure --parallel "$(nproc)" -LE 'np1|sanitized')
status=$?
echo "test: Release unit, 3-rank and unsanitized 2-rank MPI, integration tests exit $status after $((SECONDS - start)) s"
start=$SECONDS
SANITIZED_ONLY=1 "$root/scripts/sanitize.sh" -L 'unit|sanitized'
sanitized=$?
echo "test: sanitized unit and 2-rank MPI tests exit $sanitized after $((SECONDS - start)) s (build included)"
((status == 0)) && status=$sanitized
exit $status
