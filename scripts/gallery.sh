#!/usr/bin/env bash
# The example decks' pictures in README.md (docs/images/deck_*.png): runs each deck of decks/ on 2
# ranks into out/gallery/<deck>/ (a deck whose output is already there is not run again) and draws
# its last output with scripts/render.py. About 20 minutes on 2 cores, most of it ring_2x1 (the
# decks' headers give each run's time). sphere_plate_sph (37 minutes, 3.5 GB) is drawn only when
# named.
#
# Usage: scripts/gallery.sh [DECK_NAME...]     (default: every deck drawn below but sphere_plate_sph)
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${HVI_BUILD_DIR:-$root/build}
out=$root/out/gallery
images=$root/docs/images
[[ -x $build/hvi ]] || "$root/scripts/build.sh"
if [[ $(id -u) -eq 0 ]]; then
  export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
fi
mkdir -p "$out" "$images"

# Each deck's picture: the section through the impact axis for the impacts, the charge and the
# ring from outside. render.py's options (scripts/render.py --help).
declare -A views=(
  [taylor_bar]="--view y --clip y --field plastic_strain --range 0,1.5 --size 600,800 --zoom 1.2"
  [taylor_bar_fem]="--view y --clip y --field plastic_strain --range 0,1.5 --size 600,800 --zoom 1.2"
  [sphere_plate_fem]="--view y --clip y --field plastic_strain --range 0,1 --size 900,600 --zoom 2.5"
  [sphere_plate_hybrid]="--view y --clip y --field plastic_strain --range 0,1 --size 900,600 --zoom 2.5"
  [sphere_plate_sph]="--view y --clip y --field plastic_strain --range 0,1 --size 900,600 --zoom 2.5"
  [ring_2x1]="--bodies 0 --view 0.2,-0.6,1 --field damage --range 0,1 --size 900,600 --zoom 2.2"
  [detonation_column]="--view y --clip y --field pressure --size 600,800"
  [sedov_hex]="--view=-1,-1,-0.8 --field pressure --size 900,600"
)
decks=("$@")
((${#decks[@]})) || decks=(taylor_bar taylor_bar_fem sphere_plate_fem sphere_plate_hybrid ring_2x1 detonation_column
                            sedov_hex)
for deck in "${decks[@]}"; do
  if [[ -z ${views[$deck]:-} ]]; then
    echo "gallery: no picture set up for '$deck' (have: ${!views[*]})" >&2
    exit 2
  fi
  if ! ls "$out/$deck"/output_*.h5 >/dev/null 2>&1; then
    echo "gallery: mpirun -n 2 hvi run decks/$deck.toml --out $out/$deck"
    (cd "$root" && mpirun -n 2 --oversubscribe "$build/hvi" run "decks/$deck.toml" --out "$out/$deck" >"$out/$deck.log" 2>&1) ||
      { echo "gallery: the run of $deck failed, see $out/$deck.log" >&2; exit 1; }
  fi
  # shellcheck disable=SC2086  # the options are words
  "$root/scripts/render.py" "$out/$deck" ${views[$deck]} --title "decks/$deck.toml" --out "$images/deck_$deck.png"
done
