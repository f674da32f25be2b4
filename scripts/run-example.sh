#!/usr/bin/env bash
# Runs the default example, the Taylor anvil test (decks/taylor_bar.toml: a copper bar hitting a
# rigid wall at 190 m/s), on 2 MPI ranks, then says where the output is and how to look at it.
# Builds hvi first when it is not built yet. Extra arguments go to `hvi run`, e.g.
# scripts/run-example.sh --max-steps 200 for a quick look.
#
# Usage: scripts/run-example.sh [HVI RUN OPTIONS...]   (relative paths are taken from the repository root)
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${HVI_BUILD_DIR:-$root/build}
ranks=2
deck=decks/taylor_bar.toml
out=out/taylor_bar
for ((i = 1; i <= $#; ++i)); do
  if [[ ${!i} == --out ]] && ((i < $#)); then
    next=$((i + 1))
    out=${!next}
  fi
done

[[ -x $build/hvi ]] || "$root/scripts/build.sh"

if [[ $(id -u) -eq 0 ]]; then
  export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
fi

cd "$root"
echo "run-example: mpirun -n $ranks --oversubscribe $build/hvi run $deck $*"
mpirun -n "$ranks" --oversubscribe "$build/hvi" run "$deck" "$@"

[[ $out == /* ]] || out=$root/$out
# A first look without opening ParaView: a section through the bar's axis (docs/output.md).
picture=""
if /usr/bin/python3 -c "import paraview.simple" >/dev/null 2>&1 &&
  "$root/scripts/render.py" "$out" --view y --clip y --field plastic_strain --range 0,1.5 --size 600,800 \
    --title "$deck" --out "$out/plastic_strain.png" >/dev/null 2>&1; then
  picture="  plastic_strain.png the last output cut through the axis, coloured by plastic strain (scripts/render.py)
"
fi
cat <<MSG

run-example: done. The output is in $out:
  output.xdmf        every field output as one time series (open this one)
  output_*.h5        one HDF5 file per output time
  history.csv        energies and momentum over time
  run.log            what the run printed
  checkpoint_*.h5    restart files (hvi run $deck --restart FILE)
$pictureOpen it with:
  paraview $out/output.xdmf
then show it as "Points" or "Point Gaussian" (one vertex per particle) and colour by
plastic_strain; press Play to step through time. See docs/output.md.
MSG
