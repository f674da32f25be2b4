#!/usr/bin/env bash
# Application I's ring (decks/ring_2x1.toml) at several spacings and realisations of its random
# initial damage (docs/measurements.md, "Fragmentation against spacing"): the deck with both bodies'
# `spacing` replaced and, for seed K > 0, `initial_seed = K` added to the ring steel's [damage]; run
# one after the other on N ranks; then scripts/ring_fragments.py: a table of the fragments at the
# end (count, mass held, largest, speeds) per run and per spacing, and a PNG of the cumulative mass
# distributions against Mott's.
#
# Usage: scripts/ring_convergence.sh [RANKS] [OUT_DIR] [SPACINGS] [SEEDS]
#   defaults: 2 ranks, out/ring_convergence, "2e-3 1.5e-3 1.2e-3", "0 1 2". Runs already finished are
#   not repeated. On 2 cores a 2 mm ring takes about 1 minute, 1.5 mm 3 and 1.2 mm 11 (the
#   defaults: about 45 minutes).
set -uo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
ranks=${1:-2}
out=${2:-$root/out/ring_convergence}
spacings=${3:-"2e-3 1.5e-3 1.2e-3"}
seeds=${4:-"0 1 2"}
hvi=${HVI:-${HVI_BUILD_DIR:-$root/build}/hvi}
[[ -x $hvi ]] || "$root/scripts/build.sh" || exit 1
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
mkdir -p "$out"
deck=$root/decks/ring_2x1.toml
steel_include=$(sed -n 's|^include = "\(materials/ring_steel[^"]*\)"|\1|p' "$deck")
[[ -n $steel_include ]] || { echo "ring_convergence: no ring steel include in $deck"; exit 1; }

# run SPACING SEED: writes $out/ring_SPACING_seedSEED/ (skipped when it finished before).
run() {
  local spacing=$1 seed=$2 name=ring_$1_seed$2
  local dir=$out/$name steel=$root/decks/$steel_include
  if [[ -f $dir.seconds ]]; then echo "ring: $name done before"; return 0; fi
  if ((seed > 0)); then
    steel=$out/steel_seed$seed.toml
    sed "/^\[damage\]/a initial_seed = $seed" "$root/decks/$steel_include" > "$steel"
  fi
  sed -e "s|^spacing = .*|spacing = $spacing|" -e "s|include = \"$steel_include\"|include = \"$steel\"|" \
    -e "s|include = \"materials/|include = \"$root/decks/materials/|" "$deck" > "$out/$name.toml"
  echo "ring: $name on $ranks ranks"
  local start=$SECONDS
  mpirun -n "$ranks" "$hvi" run "$out/$name.toml" --out "$dir" > "$dir.log" 2>&1 ||
    { tail -5 "$dir.log"; echo "ring: $name failed"; return 1; }
  echo $((SECONDS - start)) > "$dir.seconds"
}
for s in $spacings; do
  for k in $seeds; do run "$s" "$k" || exit 1; done
done
/usr/bin/python3 "$root/scripts/ring_fragments.py" "$out" --spacings $spacings --seeds $seeds
