#!/usr/bin/env bash
# The ballistic limit of a deck by bisection on the impact speed (issue 22; until `hvi v50`
# exists). DECK is a deck whose impactor velocity is written with the placeholder SPEED (m/s, along
# the impact direction, e.g. velocity = [0, 0, -SPEED]); it must have [metrics] impactor and target,
# and an end time long enough for the outcome to show (metrics.csv `perforated`, docs/output.md).
# The deck's includes are found from its own folder, as in a normal run.
# First LOW must stop and HIGH perforate (else exit 1), then each step runs the middle speed and
# keeps the half that still brackets the limit, until the bracket is at most TOLERANCE wide.
# Prints one line per run and writes OUT/v50.csv (speed, perforated, residual velocity, plug mass,
# Recht-Ipson's v_bl from that run) and OUT/v50.png (scripts/plot_v50.py: the residual velocities,
# the Recht-Ipson fit, v50, and V50_REFERENCE when set, a measured limit to compare with). The
# table's last line: v50 = middle of the final bracket.
# Recht-Ipson: v_r = m / (m + m_plug) sqrt(v0^2 - v_bl^2), so each perforating run gives
# v_bl = sqrt(v0^2 - ((m + m_plug) v_r / m)^2) (m the impactor's mass, m_plug 0 without a plug): a
# check that the bisection and the residual velocities agree.
#
# Usage: scripts/v50.sh DECK LOW HIGH [TOLERANCE m/s (default 10)] [RANKS (default 2)] [OUT]
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
deck=${1:?usage: scripts/v50.sh DECK LOW HIGH [TOLERANCE] [RANKS] [OUT]}
low=${2:?LOW speed (m/s)}
high=${3:?HIGH speed (m/s)}
tolerance=${4:-10}
ranks=${5:-2}
out=${6:-$root/out/v50}
hvi=${HVI:-$root/build/hvi}
python=/usr/bin/python3
[[ -f $deck ]] || { echo "v50: no deck $deck" >&2; exit 2; }
grep -q SPEED "$deck" || { echo "v50: $deck has no SPEED placeholder" >&2; exit 2; }
mkdir -p "$out" && out=$(cd "$out" && pwd)
deck_dir=$(cd "$(dirname "$deck")" && pwd)
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1

# run SPEED: runs the deck at that speed (once; a finished run in OUT is reused) and prints
# "speed perforated residual plug_mass v_bl".
run() {
  local speed=$1 name="v$1"
  # The copy sits next to the deck, so that its includes resolve as the deck's own do.
  local copy="$deck_dir/.v50_$$_$name.toml"
  if [[ ! -f $out/$name/metrics.csv ]]; then
    sed "s/SPEED/$speed/g" "$deck" > "$copy"
    mpirun -n "$ranks" "$hvi" run "$copy" --out "$out/$name" > "$out/$name.log" 2>&1 ||
      { rm -f "$copy"; tail -5 "$out/$name.log" >&2; echo "v50: the run at $speed m/s failed" >&2; exit 1; }
    rm -f "$copy"
  fi
  "$python" - "$out/$name/metrics.csv" "$speed" <<'PYTHON'
import csv, math, sys
m = {r["metric"]: float(r["value"]) for r in csv.DictReader(open(sys.argv[1]))}
v0 = float(sys.argv[2])
if "perforated" not in m:
    raise SystemExit("v50: metrics.csv has no 'perforated': the deck needs [metrics] impactor and target")
mass = m["largest_fragment_mass"] / m["largest_fragment_mass_fraction"]
plug = 0.0 if math.isnan(m["plug_mass"]) else m["plug_mass"]
v_r = m["residual_velocity"]
v_bl = float("nan")
if m["perforated"] == 1:
    v_bl = math.sqrt(max(v0**2 - ((mass + plug) * v_r / mass) ** 2, 0.0))
print(f"{v0:g} {int(m['perforated'])} {v_r:.1f} {plug:.4e} {v_bl:.1f}")
PYTHON
}

echo "speed_m_s,perforated,residual_velocity_m_s,plug_mass_kg,recht_ipson_v_bl_m_s" > "$out/v50.csv"
record() { echo "$1" | tr ' ' ',' >> "$out/v50.csv"; echo "v50: $1"; }
line=$(run "$low"); record "$line"
[[ $(echo "$line" | cut -d' ' -f2) == 0 ]] || { echo "v50: LOW $low m/s perforates: lower it" >&2; exit 1; }
line=$(run "$high"); record "$line"
[[ $(echo "$line" | cut -d' ' -f2) == 1 ]] || { echo "v50: HIGH $high m/s does not perforate: raise it" >&2; exit 1; }
while "$python" -c "import sys; sys.exit(0 if $high - $low > $tolerance else 1)"; do
  mid=$("$python" -c "print(f'{($low + $high) / 2:g}')")
  line=$(run "$mid"); record "$line"
  if [[ $(echo "$line" | cut -d' ' -f2) == 1 ]]; then high=$mid; else low=$mid; fi
done
v50=$("$python" -c "print(f'{($low + $high) / 2:g}')")
echo "v50: $v50 m/s (stopped at $low, perforated at $high; $out/v50.csv)"
echo "v50,$v50,,," >> "$out/v50.csv"
"$python" "$root/scripts/plot_v50.py" "$out/v50.csv" ${V50_REFERENCE:+--reference "$V50_REFERENCE"} >/dev/null &&
  echo "v50: the residual velocities and the Recht-Ipson fit: $out/v50.png"
