#!/usr/bin/env bash
# Issue 22's suspect study (docs/measurements.md "Why the plate dishes"): the thesis's surrogate at
# 700 m/s on a clamped 6.5 mm MARS 300 plate (tests/bench/plugging/surrogate_plate.toml), once as it
# is and once per suspect with that one thing changed, each run on RANKS ranks; then
# scripts/plug_metrics.py tabulates the plug's edge for every run. A run already finished in OUT is
# not run again. Each run at 0.75 mm takes a few minutes on one core; "fine" (0.5 mm) about 5 times
# that.
#
# Usage: [END=15e-6] [SPEED=560] scripts/plug_suspects.sh [RANKS] [OUT] [VARIANTS]
#   RANKS     ranks per run (default 1; two runs go side by side when RANKS is 1)
#   OUT       output folder (default out/plug_suspects)
#   VARIANTS  names from the list below (default: all but "fine")
#   END       end time of every run (default: the deck's 20 us)
#   SPEED     impact speed in m/s (default: the deck's 700)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
ranks=${1:-1}
out=${2:-$root/out/plug_suspects}
end_time=${END:-}
speed=${SPEED:-}
variants=${3:-"base no_thermal_pressure coupled elastic_surrogate viscous_hourglass assumed_strain no_rate_damage surrogate_no_damage surrogate_no_heating"}
hvi=${HVI:-$root/build/hvi}
mkdir -p "$out" && out=$(cd "$out" && pwd)
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1

# material FILE SED...: a copy of MARS 300 with the sed edits applied.
material() {
  local file=$out/materials/$1
  shift
  mkdir -p "$out/materials"
  sed "$@" "$root/decks/materials/mars300.toml" >"$file"
  echo "$file"
}
mars300=$root/decks/materials/mars300.toml
no_gamma=$(material mars300_gamma0_zero.toml -e 's/^gamma0 = .*/gamma0 = 0/')
coupled=$(material mars300_coupled.toml -e '/^D5 = /a coupling = 0.3')
elastic=$(material mars300_elastic.toml -e '/^\[strength\]/,/^strain_rate_ref/c [strength]\nkind = "elastic"' -e '/^\[damage\]/,$d')
no_rate=$(material mars300_no_rate_damage.toml -e 's/^D4 = .*/D4 = 0/')
no_damage=$(material mars300_no_damage.toml -e '/^\[damage\]/,$d')
no_heating=$(material mars300_no_heating.toml -e 's/^taylor_quinney = .*/taylor_quinney = 0/')

# deck NAME SPACING PLATE SURROGATE FEM: the study deck with its placeholders filled in.
deck() {
  mkdir -p "$out/$1"
  sed -e "s|= SPACING|= $2|" -e "s|MATERIAL_PLATE|$3|" -e "s|MATERIAL_SURROGATE|$4|" -e "s|^FEM$|$5|" \
    "$root/tests/bench/plugging/surrogate_plate.toml" >"$out/$1/deck.toml"
  if [[ -n $end_time ]]; then sed -i "s|^end_time = .*|end_time = $end_time|" "$out/$1/deck.toml"; fi
  if [[ -n $speed ]]; then sed -i "s|^velocity = \[0, 0, -700\]|velocity = [0, 0, -$speed]|" "$out/$1/deck.toml"; fi
}
stiffness='hourglass = { kind = "stiffness", coefficient = 0.05 }'
for name in $variants; do
  case $name in
    base) deck base 0.75e-3 "$mars300" "$mars300" "$stiffness" ;;
    no_thermal_pressure) deck "$name" 0.75e-3 "$no_gamma" "$mars300" "$stiffness" ;;
    coupled) deck "$name" 0.75e-3 "$coupled" "$mars300" "$stiffness" ;;
    elastic_surrogate) deck "$name" 0.75e-3 "$mars300" "$elastic" "$stiffness" ;;
    viscous_hourglass) deck "$name" 0.75e-3 "$mars300" "$mars300" 'hourglass = { kind = "viscous", coefficient = 0.1 }' ;;
    assumed_strain) deck "$name" 0.75e-3 "$mars300" "$mars300" 'element = "assumed_strain"\nhourglass = { kind = "stiffness", coefficient = 0.005 }' ;;
    no_rate_damage) deck "$name" 0.75e-3 "$no_rate" "$mars300" "$stiffness" ;;
    surrogate_no_damage) deck "$name" 0.75e-3 "$mars300" "$no_damage" "$stiffness" ;;
    surrogate_no_heating) deck "$name" 0.75e-3 "$mars300" "$no_heating" "$stiffness" ;;
    elastic_surrogate_fine) deck "$name" 0.5e-3 "$mars300" "$elastic" "$stiffness" ;;
    elastic_surrogate_assumed_strain) deck "$name" 0.75e-3 "$mars300" "$elastic" 'element = "assumed_strain"\nhourglass = { kind = "stiffness", coefficient = 0.005 }' ;;
    fine) deck fine 0.5e-3 "$mars300" "$mars300" "$stiffness" ;;
    *) echo "plug_suspects.sh: unknown variant '$name'" >&2; exit 2 ;;
  esac
done

# run NAME: one run, skipped when its run.log says it ended.
run() {
  local dir=$out/$1
  if grep -qs "^done: " "$dir/out/run.log"; then return 0; fi
  rm -rf "$dir/out"
  mpirun -n "$ranks" "$hvi" run "$dir/deck.toml" --out "$dir/out" >"$dir/run.txt" 2>&1 \
    || echo "plug_suspects.sh: $1 failed (exit $?), see $dir/run.txt" >&2
}
if ((ranks == 1)); then
  set -- $variants
  while (($#)); do
    run "$1" &
    if (($# > 1)); then run "$2" & fi
    wait
    shift $(($# > 1 ? 2 : 1))
  done
else
  for name in $variants; do run "$name"; done
fi
/usr/bin/python3 "$root/scripts/plug_metrics.py" "$out" $variants | tee "$out/summary.txt"
