#!/usr/bin/env bash
# How honest `hvi check`'s step estimate is: for each deck in decks/ (or those given), the steps
# hvi check estimates from the time-step limits at t = 0 against the steps the run takes, on 2 ranks.
# Prints a markdown table (docs/deck.md "Set-up checks" gives the last one). Long: it runs every deck to
# its end (the sphere-plate SPH deck alone takes about 40 minutes on 2 cores).
#
# Usage: scripts/step_estimates.sh [DECK.toml ...]      (OUT: out/step_estimates)
set -uo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
hvi=${HVI:-$root/build/hvi}
out=${OUT:-$root/out/step_estimates}
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
mkdir -p "$out"
decks=("$@")
((${#decks[@]} > 0)) || decks=("$root"/decks/*.toml)
echo "| deck | estimated steps | steps taken | ratio |"
echo "| --- | --- | --- | --- |"
for deck in "${decks[@]}"; do
  name=$(basename "$deck" .toml)
  estimate=$("$hvi" check "$deck" 2>&1 | sed -n 's/.*about \([0-9]*\) steps to end_time.*/\1/p')
  mpirun -n 2 "$hvi" run "$deck" --out "$out/$name" >"$out/$name.log" 2>&1
  taken=$(sed -n 's/^done: \([0-9]*\) steps.*/\1/p' "$out/$name/run.log")
  ratio=$(awk -v e="$estimate" -v t="$taken" 'BEGIN { if (e > 0) printf "%.2f", t / e; else print "-" }')
  echo "| $name | $estimate | $taken | $ratio |"
done
