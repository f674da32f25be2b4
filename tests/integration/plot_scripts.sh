#!/usr/bin/env bash
# The plotting helpers run headless with Debian's python3 and write PNGs: scripts/plot_history.py
# on a generated history.csv (docs/output.md columns plus the extras hvi writes) and
# scripts/plot_fragments.py on a generated fragment table, with and without --expected-mass, and on
# a distribution CSV, scripts/plot_v50.py on a v50.csv whose residual velocities lie on a known
# Recht-Ipson curve (its fit must give back a and v_bl), and scripts/ring_fragments.py on two generated ring runs (its table must count
# the 32 fragments and the 4 of at least 1 g of each, and give the mean of the two seeds); each must
# exit 0 and leave a non-empty PNG (checked by its signature). Bad
# input (a CSV without the columns) must fail with a message. Without matplotlib the test is
# skipped (exit 0, with a message).
#
# Usage (tests/CMakeLists.txt): bash plot_scripts.sh HVI_EXE SOURCE_DIR WORK_DIR MPIEXEC
set -u
SRC=${2:?usage: plot_scripts.sh HVI_EXE SOURCE_DIR WORK_DIR MPIEXEC}
WORK=${3:?work dir}
PYTHON=/usr/bin/python3

if ! "$PYTHON" -c 'import matplotlib' 2>/dev/null; then
  echo "SKIPPED: $PYTHON cannot import matplotlib (Debian: apt-get install python3-matplotlib)"
  exit 0
fi
rm -rf "$WORK" && mkdir -p "$WORK" && cd "$WORK" || exit 1

"$PYTHON" - <<'PYTHON' || exit 1
import math
with open("history.csv", "w") as f:
    f.write("time,step,dt,kinetic_energy,internal_energy,contact_energy,total_energy,momentum_x,momentum_y,"
            "momentum_z,external_work,energy_error,mass\n")
    for step in range(50):
        t = 1e-6 * step
        kinetic = 100.0 * math.exp(-step / 20.0)
        internal = 100.0 - kinetic
        f.write(f"{t:.10e},{step},1.0e-06,{kinetic:.10e},{internal:.10e},0,{kinetic + internal:.10e},"
                f"{0.1 * math.cos(step):.10e},0,{-2.0:.10e},0,0,1.0\n")
with open("fragments.csv", "w") as f:
    f.write("fragment,particles,mass,x,y,z,vx,vy,vz,speed,kinetic_energy\n")
    masses = sorted([2e-3 * 0.8 ** k for k in range(30)] + [1e-4, 1e-4], reverse=True)
    for k, m in enumerate(masses):
        f.write(f"{k + 1},{int(m / 1e-6)},{m:.10e},0,0,0,100,0,0,100,{0.5 * m * 1e4:.10e}\n")
with open("fragments_distribution.csv", "w") as f:
    f.write("mass,count_greater_or_equal\n2.0e-03,1\n1.0e-03,3\n1.0e-04,10\n")
# v50.csv as hvi v50 writes it, residual velocities exactly on Recht-Ipson's curve
# v_r = 0.8 sqrt(v^2 - 200^2): the fit must give back a = 0.8 and v_bl = 200 m/s.
with open("v50.csv", "w") as f:
    f.write("speed_m_s,perforated,residual_velocity_m_s,plug_mass_kg\n150,0,20.0,0\n")
    for v in (250.0, 300.0, 400.0):
        f.write(f"{v},1,{0.8 * math.sqrt(v * v - 200.0**2):.12g},1e-4\n")
    f.write("v50,206.25,,\n")
with open("not_a_table.csv", "w") as f:
    f.write("a,b\n1,2\n")
PYTHON

fail=0
check_png() {  # check_png FILE WHAT
  if [ ! -s "$1" ] || [ "$(head -c 8 "$1" | od -An -tx1 | tr -d ' \n')" != "89504e470d0a1a0a" ]; then
    echo "FAIL: $2 did not write a PNG $1"
    fail=1
  fi
}
run() {  # run WHAT COMMAND...
  local what=$1
  shift
  if ! "$@" >"$what.log" 2>&1; then
    cat "$what.log"
    echo "FAIL: $what exited with an error"
    fail=1
  fi
}

run history "$PYTHON" "$SRC/scripts/plot_history.py" history.csv
check_png history.png "plot_history.py (default output name)"
run history_out "$PYTHON" "$SRC/scripts/plot_history.py" history.csv energy.png
check_png energy.png "plot_history.py history.csv energy.png"
run fragments "$PYTHON" "$SRC/scripts/plot_fragments.py" fragments.csv
check_png fragments.png "plot_fragments.py (default output name)"
run fragments_normalised "$PYTHON" "$SRC/scripts/plot_fragments.py" fragments.csv normalised.png --expected-mass 0.01
check_png normalised.png "plot_fragments.py --expected-mass"
run distribution "$PYTHON" "$SRC/scripts/plot_fragments.py" fragments_distribution.csv distribution.png
check_png distribution.png "plot_fragments.py on a distribution CSV"

run v50 "$PYTHON" "$SRC/scripts/plot_v50.py" v50.csv --reference 210 --reference-label "a measured v50"
check_png v50.png "plot_v50.py (default output name)"
if ! grep -q "Recht-Ipson fit to 3 perforating runs: a = 0.8, v_bl = 200 m/s" v50.log; then
  cat v50.log; echo "FAIL: plot_v50.py's Recht-Ipson fit does not give back a = 0.8, v_bl = 200 m/s"; fail=1
fi
"$PYTHON" "$SRC/scripts/plot_v50.py" not_a_table.csv bad.png >bad.log 2>&1
if (($? != 2)) || ! grep -q "not a v50.csv" bad.log; then
  cat bad.log; echo "FAIL: plot_v50.py on a table without its columns: expected exit 2 and a message"; fail=1
fi

for seed in 0 1; do
  mkdir -p "rings/ring_2e-3_seed$seed" && cp fragments.csv "rings/ring_2e-3_seed$seed/fragments_000001.csv" &&
    cp history.csv "rings/ring_2e-3_seed$seed/history.csv"
done
run ring_fragments "$PYTHON" "$SRC/scripts/ring_fragments.py" rings --spacings 2e-3 --seeds 0 1 2
check_png rings/ring_fragments.png "ring_fragments.py"
if ! grep -q '^| 2 | 1 | 32 | 4 |' ring_fragments.log || ! grep -q '^| 2 | mean (range) | 32.0 (32.0-32.0) | 4.0 (4.0-4.0) |' ring_fragments.log ||
  ! grep -q '^| 2 | 2 | not run |' ring_fragments.log; then
  cat ring_fragments.log
  echo "FAIL: ring_fragments.py's table should count 32 fragments, 4 of at least 1 g, in each seed's run, and list seed 2 as not run"
  fail=1
fi

if "$PYTHON" "$SRC/scripts/plot_fragments.py" not_a_table.csv bad.png >bad.log 2>&1 || ! grep -q "no 'mass' column" bad.log; then
  cat bad.log
  echo "FAIL: plot_fragments.py should reject a CSV without a mass column"
  fail=1
fi
if "$PYTHON" "$SRC/scripts/plot_history.py" not_a_table.csv bad.png >bad.log 2>&1 || ! grep -q "missing columns" bad.log; then
  cat bad.log
  echo "FAIL: plot_history.py should reject a CSV without the history columns"
  fail=1
fi

((fail == 0)) && echo "OK: plot_history.py, plot_fragments.py, plot_v50.py and ring_fragments.py write PNGs"
exit $fail
