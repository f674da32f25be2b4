#!/usr/bin/env bash
# [sph] vacuum_density_ratio (docs/deck.md extension): a hot ideal-gas ball (100 kg/m^3, 55 MJ/kg) expands
# into vacuum for 1 us. With the ratio 0.05, the particles whose density fell below 5 kg/m^3 have
# left the interactions (failed) and carry no pressure, every other particle is denser than that,
# and some of each exist; without the ratio no particle fails. Skipped without h5py.
# Usage (tests/CMakeLists.txt): bash vacuum_cutoff.sh HVI_EXE SOURCE_DIR WORK_DIR MPIEXEC
set -u
HVI=${1:?usage: vacuum_cutoff.sh HVI_EXE SOURCE_DIR WORK_DIR MPIEXEC}
WORK=${3:?work dir}
MPIEXEC=${4:?mpiexec}
PYTHON=/usr/bin/python3
if ! "$PYTHON" -c 'import h5py, numpy' 2>/dev/null; then
  echo "SKIPPED: $PYTHON cannot import h5py and numpy"
  exit 0
fi
rm -rf "$WORK" && mkdir -p "$WORK" && cd "$WORK" || exit 1
for ratio in 0.05 0; do
  cat > ball_$ratio.toml <<DECK
[run]
end_time = 1e-6
[sph]
vacuum_density_ratio = $ratio
[[material]]
name = "gas"
density = 100
eos = { kind = "ideal_gas", gamma = 1.4 }
strength = { kind = "none" }
[[body]]
name = "ball"
material = "gas"
spacing = 1e-3
shape = { kind = "sphere", radius = 6e-3 }
[[initial]]
body = "ball"
internal_energy = 5000.0
DECK
  "$MPIEXEC" --oversubscribe -n 2 "$HVI" run ball_$ratio.toml --out out_$ratio > run_$ratio.log 2>&1 ||
    { echo "FAIL: ratio $ratio did not run"; tail -3 run_$ratio.log; exit 1; }
done
"$PYTHON" - <<'PYTHON'
import glob, sys
import h5py, numpy as np
def last(out):
    with h5py.File(sorted(glob.glob(f"{out}/output_*.h5"))[-1], "r") as f:
        p = f["particles"]
        return p["failed"][:], p["density"][:], p["pressure"][:]
failures = []
failed, rho, p = last("out_0.05")
cut = 0.05 * 100
if not (0 < failed.sum() < len(failed)): failures.append(f"expected some but not all particles retired, got {failed.sum()} of {len(failed)}")
if failed.sum() and rho[failed == 1].max() >= cut: failures.append(f"a retired particle is denser than {cut}: {rho[failed == 1].max()}")
if failed.sum() and np.abs(p[failed == 1]).max() != 0.0: failures.append("a retired particle carries pressure")
if (failed == 0).sum() and rho[failed == 0].min() < cut: failures.append(f"an active particle is below {cut}: {rho[failed == 0].min()}")
if last("out_0")[0].sum() != 0: failures.append("particles retired without vacuum_density_ratio")
if failures:
    print("\n".join("FAIL: " + f for f in failures)); sys.exit(1)
print(f"vacuum cutoff: {failed.sum()} of {len(failed)} particles retired below {cut} kg/m^3")
PYTHON
