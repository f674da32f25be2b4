#!/usr/bin/env bash
# The Taylor bar at several spacings, SPH and FE side by side (docs/measurements.md, "Taylor bar
# convergence"): decks/taylor_bar.toml and decks/taylor_bar_fem.toml with their `spacing` replaced,
# run one after the other on N ranks, then a table of the final length and foot diameter against
# spacing, with the experiment (16.2 mm long, about 13 mm foot; Johnson & Cook 1983, Wilkins &
# Guinan 1973), and a PNG of both.
#
# How the shape is measured, from the last field output (the bar at rest on the wall at z = 0):
#   FE:  length = the highest node's z; foot diameter = twice the largest node distance from the axis.
#   SPH: each particle stands for a cube of its spacing, so the surfaces lie half a spacing beyond the
#        outermost centres: length = highest z + s/2; foot diameter = 2 (largest radius + s/2).
#
# Usage: scripts/taylor_convergence.sh [RANKS] [OUT_DIR] [SPH_SPACINGS] [FE_SPACINGS] [EXTRA_SPH_TOML]
#   defaults: 2 ranks, out/taylor_convergence, "0.4e-3 0.3e-3 0.2e-3", "0.6e-3 0.4e-3 0.3e-3 0.2e-3".
#   EXTRA_SPH_TOML is a `key = value` line put in the [sph] table of the SPH decks, in place of the
#   deck's own line of that key (to measure a setting, e.g. 'viscosity = { alpha = 0.5, beta = 1.0,
#   eps = 0.01 }'). Runs already finished are not repeated.
# Takes about 40 minutes on 2 cores with the defaults (the 0.2 mm SPH bar is 137 000 particles).
set -uo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
ranks=${1:-2}
out=${2:-$root/out/taylor_convergence}
sph_spacings=${3:-"0.4e-3 0.3e-3 0.2e-3"}
fe_spacings=${4:-"0.6e-3 0.4e-3 0.3e-3 0.2e-3"}
extra_sph=${5:-}
hvi=${HVI:-${HVI_BUILD_DIR:-$root/build}/hvi}
[[ -x $hvi ]] || "$root/scripts/build.sh" || exit 1
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
mkdir -p "$out"

# run METHOD SPACING: writes $out/METHOD_SPACING/ (skipped when its history ends at end_time).
run() {
  local method=$1 spacing=$2 deck=$root/decks/taylor_bar.toml
  [[ $method == fem ]] && deck=$root/decks/taylor_bar_fem.toml
  local name=${method}_${spacing} dir=$out/${method}_${spacing}
  if [[ -f $dir.seconds ]]; then echo "taylor: $name done before"; return 0; fi
  sed -e "s|^spacing = .*|spacing = $spacing|" -e "s|include = \"materials/|include = \"$root/decks/materials/|" \
    "$deck" > "$out/$name.toml"
  if [[ $method == sph && -n $extra_sph ]]; then  # replaces the deck's line of the same key
    sed -i -e "/^${extra_sph%% *} = /d" -e "/^\[sph\]/a $extra_sph" "$out/$name.toml"
  fi
  echo "taylor: $name on $ranks ranks"
  local start=$SECONDS
  mpirun -n "$ranks" "$hvi" run "$out/$name.toml" --out "$dir" > "$dir.log" 2>&1 ||
    { tail -5 "$dir.log"; echo "taylor: $name failed"; return 1; }
  echo $((SECONDS - start)) > "$dir.seconds"
}
for s in $sph_spacings; do run sph "$s" || exit 1; done
for s in $fe_spacings; do run fem "$s" || exit 1; done

/usr/bin/python3 "$root/scripts/taylor_shape.py" "$out" "$ranks" --sph $sph_spacings --fem $fe_spacings
