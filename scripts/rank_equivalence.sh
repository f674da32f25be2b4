#!/usr/bin/env bash
# Runs decks on 1 rank and on RANKS ranks for STEPS steps and compares the two final checkpoints
# bit for bit, rows matched by id (tests/support/compare_checkpoints.py): SPH, FE and hybrid
# results do not depend on the partition (docs/reliability.md "Repeatable results").
#
# Usage: scripts/rank_equivalence.sh [STEPS] [RANKS] [DECK...]   (default 40, 2, every deck in decks/)
#        env HVI (the executable, default build/hvi), OUT (work folder, default out/rank_equivalence)
# Exit 0 when every deck gives the same bits, 1 otherwise.
set -u
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
steps=${1:-40}
ranks=${2:-2}
shift $(($# < 2 ? $# : 2))
decks=("$@")
((${#decks[@]})) || decks=("$root"/decks/*.toml)
hvi=${HVI:-$root/build/hvi}
out=${OUT:-$root/out/rank_equivalence}
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
mkdir -p "$out" || exit 1
status=0
checkpoint=$(printf 'checkpoint_%09d.h5' "$steps")
for deck in "${decks[@]}"; do
  name=$(basename "$deck" .toml)
  start=$SECONDS
  for n in 1 "$ranks"; do
    rm -rf "$out/${name}_np$n"
    if ! mpiexec -n "$n" "$hvi" run "$deck" --out "$out/${name}_np$n" --max-steps "$steps" >"$out/${name}_np$n.log" 2>&1; then
      echo "FAIL $name: the run on $n ranks failed (log $out/${name}_np$n.log)"
      status=1
      continue 2
    fi
  done
  if report=$(/usr/bin/python3 "$root/tests/support/compare_checkpoints.py" "$out/${name}_np1/$checkpoint" \
      "$out/${name}_np$ranks/$checkpoint"); then
    echo "ok   $name: 1 and $ranks ranks, $steps steps: $(tail -1 <<<"$report") ($((SECONDS - start)) s)"
  else
    echo "FAIL $name: 1 and $ranks ranks differ after $steps steps:"
    sed 's/^/       /' <<<"$report"
    status=1
  fi
done
exit $status
