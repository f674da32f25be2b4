#!/bin/bash
# SPH throughput on 1 and 2 ranks (issue 2 "Performance"): an elastic block of 48^3 particles with
# about 57 neighbours each; prints particle-steps per second per core and the parallel efficiency.
# Then the same block with the compatible energy update on one core (its cost), and the hex element
# pass on one core (30^3 elements, LULESH's default size): element-cycles per
# second per core for Sedov and for elastic-plastic steel with each hourglass form and B-bar.
# Usage: scripts/bench.sh [steps] [edge]      (SPH's; run on an otherwise idle machine)
set -eu
cd "$(dirname "$0")/.."
BUILD=${HVI_BUILD_DIR:-build}
STEPS=${1:-60}
EDGE=${2:-48}
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
[ -x "$BUILD/tests/bench/sph_block_bench" ] || scripts/build.sh
bench=$BUILD/tests/bench/sph_block_bench
declare -A rate
for ranks in 1 2; do
  line=$(mpirun --oversubscribe -n "$ranks" "$bench" "$STEPS" "$EDGE" | tee /dev/stderr | grep "per core")
  rate[$ranks]=$(echo "$line" | awk '{print $(NF-2)}')
done
awk -v one="${rate[1]}" -v two="${rate[2]}" 'BEGIN {
  printf "per core: 1 rank %.4g, 2 ranks %.4g particle-steps/s; parallel efficiency on 2 ranks %.1f %%\n",
         one, two, 100 * two / one }'
# The same block with the compatible energy update ([sph] energy = "compatible"), on one core.
compatible=$(mpirun --oversubscribe -n 1 "$bench" "$STEPS" "$EDGE" 50 compatible | tee /dev/stderr | grep "per core")
awk -v one="${rate[1]}" -v c="$(echo "$compatible" | awk '{print $(NF-2)}')" 'BEGIN {
  printf "compatible energy on 1 rank: %.4g particle-steps/s, %.0f %% of the material update'"'"'s time more\n",
         c, 100 * (one / c - 1) }'
"$BUILD/tests/bench/hex_element_bench" 100 30
