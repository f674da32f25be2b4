#!/bin/bash
# A numerical blow-up stops every rank cleanly (exit code 3) with a message and an emergency
# checkpoint, and a time step below [run] dt_min does the same; on 1 and on 2 ranks, never hanging.
# The failing state can be looked at: a field output of it is written too, the last step of
# output.xdmf, at the emergency checkpoint's step.
# Usage (ctest): numerical_failure.sh HVI SOURCE_DIR WORK_DIR MPIEXEC
set -u
HVI=$1; WORK=$3; MPIEXEC=$4
rm -rf "$WORK" && mkdir -p "$WORK" && cd "$WORK" || exit 1
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

# A steel block thrown at a stiff wall with cfl = 1 and no artificial viscosity: the explicit scheme
# is unstable and the density goes negative within a few steps.
cat > unstable.toml <<'DECK'
[run]
end_time = 20e-6
cfl = 1.0
[sph]
viscosity = { alpha = 0.0, beta = 0.0 }
[[material]]
name = "steel"
include = "materials/steel_elastic.toml"
[[body]]
name = "block"
material = "steel"
spacing = 1e-3
shape = { kind = "box", min = [0, 0, 0.5e-3], max = [10e-3, 10e-3, 10.5e-3] }
velocity = [0, 0, -500]
[[wall]]
point = [0, 0, 0]
normal = [0, 0, 1]
penalty = 50
DECK
# A sound run whose time step is below an absurd dt_min from the start.
cat > small_dt.toml <<'DECK'
[run]
end_time = 1e-6
dt_min = 1e-3
[[material]]
name = "steel"
include = "materials/steel_elastic.toml"
[[body]]
name = "block"
material = "steel"
spacing = 1e-3
shape = { kind = "box", min = [0, 0, 0], max = [5e-3, 5e-3, 5e-3] }
DECK

for ranks in 1 2; do
  for deck in unstable small_dt; do
    out="$WORK/out_${deck}_np$ranks"
    timeout 300 "$MPIEXEC" --oversubscribe -n "$ranks" "$HVI" run "$deck.toml" --out "$out" > "$deck.np$ranks.log" 2>&1
    code=$?
    [ "$code" -eq 3 ] || fail "$deck on $ranks ranks: exit code $code, expected 3"
    grep -q "error: " "$deck.np$ranks.log" || fail "$deck on $ranks ranks: no error message"
    ls "$out"/checkpoint_*.h5 > /dev/null 2>&1 || fail "$deck on $ranks ranks: no emergency checkpoint"
    ls "$out"/*.tmp > /dev/null 2>&1 && fail "$deck on $ranks ranks: a half-written file was left behind"
    /usr/bin/python3 - "$out" <<'PY' || fail "$deck on $ranks ranks: no field output of the failing state"
import glob, sys, h5py
out = sys.argv[1]
checkpoint = sorted(glob.glob(out + "/checkpoint_*.h5"))[-1]
last = sorted(glob.glob(out + "/output_*.h5"))[-1]
with h5py.File(checkpoint) as c, h5py.File(last) as f:
    step = int(c.attrs["step"])
    assert int(f.attrs["step"]) == step, (int(f.attrs["step"]), step)
    assert f["particles/position"].shape[0] > 0
xdmf = open(out + "/output.xdmf").read()
assert last.split("/")[-1] in xdmf, "the failing state's output is not in output.xdmf"
PY
  done
  # The unstable run is caught by whichever guard trips first: a non-finite state, the collapse
  # of the time step or the energy error.
  grep -qE "non-finite|dt_min_ratio|energy_error_limit" "unstable.np$ranks.log" ||
    fail "unstable: message does not say what failed"
  grep -q "fell below dt_min" "small_dt.np$ranks.log" || fail "small_dt: message does not name dt_min"
done

if [ "$failures" -ne 0 ]; then
  echo "$failures failure(s)"
  exit 1
fi
echo "numerical failures stop cleanly with exit code 3 and an emergency checkpoint"
