#!/usr/bin/env bash
# Perforation metrics (metrics.csv: target_pieces, plug_mass, plug_velocity, perforated; docs/output.md)
# on a plate that plugs: tests/data/decks/perforation_fem.toml, a blunt elastic steel cylinder
# (0.588 g, radius 2 mm) on a clamped 2 mm Al 6061-T6 plate, FE. Its ballistic limit lies between
# 200 and 206 m/s (hvi v50, then scripts/v50.sh, and a sweep; Recht-Ipson fits the residual velocities at 206-600
# m/s with 199-210 m/s: docs/measurements.md "A plug at last").
#   - 100 m/s, well below: the plate stays one piece, no plug, not perforated, the cylinder rebounds;
#   - 600 m/s, well above: perforated by a plug sheared out at the cylinder's
#     edge. Its mass lies within 0.6-1.2 of the plate's cylinder under the projectile (pi r^2 T rho =
#     67.9 mg; the elements that erode in the band take part of it), it moves ahead of the cylinder,
#     the cylinder keeps less than the momentum bound m v0 / (m + m_plug), and its residual velocity
#     is within 5 % of Recht-Ipson's m / (m + m_plug) sqrt(v0^2 - v_bl^2) with v_bl = 205 m/s;
#   - mesh convergence with the regularised failure strain (docs/deck.md [damage]: h_ref 0.4 mm,
#     eps_loc 0.03): at 300 m/s the residual velocity on 0.4 and 0.3 mm meshes agrees within 3 %
#     (measured 177.6 and 180.3 m/s; 0.2 mm: see docs/measurements.md "Failure that converges with the
#     mesh"; the cylinder's velocity has settled by 15 us, so those runs end at 16 us). Without the
#     regularisation it does not: 202.2 and 218.0 m/s, the finer band failing sooner;
#   - the same plate as SPH particles (0.4 mm lattice, 6320 particles; pieces are its fragments):
#     100 m/s stopped, 600 m/s perforated with a plug of 0.45-1.2 of the hand value (the failed
#     particles around the plug, about a spacing wide, are dust: a plug of radius r - 1.5 spacings
#     is 0.49 of it);
#   - the same plate as a hybrid plate (an SPH core of radius 4 mm tied to an FE ring, 16 mm square;
#     [metrics] target means the core): 600 m/s perforated with a plug of 0.45-1.2 of the hand value
#     ahead of the cylinder (measured: 42.7 mg at 535 m/s, the cylinder at 514 m/s, as the SPH plate).
# Usage (tests/CMakeLists.txt): bash perforation.sh HVI_EXE SOURCE_DIR WORK_DIR MPIEXEC
# processors: 2
set -u
HVI=${1:?usage: perforation.sh HVI_EXE SOURCE_DIR WORK_DIR MPIEXEC}
SRC=${2:?source dir}
WORK=${3:?work dir}
MPIEXEC=${4:?mpiexec}
PYTHON=/usr/bin/python3
rm -rf "$WORK" && mkdir -p "$WORK" && cd "$WORK" || exit 1
HYBRID='/^name = "plate"/,/^shape/ { /^method = "fem"/d; s/^shape = .*/shape = { kind = "hybrid_plate", size = [16e-3, 16e-3], thickness = 2e-3, core_radius = 4e-3, center = [0, 0, -1e-3] }/ }; s/radius = 9e-3, inner_radius/radius = 12e-3, inner_radius/'
REGULARISED='s/minimum_failure_strain = 0.2 }/minimum_failure_strain = 0.2, regularisation_length = 0.4e-3, localisation_strain = 0.03 }/'
run() {  # speed end ranks name [sph | SED expression]
  sed -e "s/SPEED/$1/; s/END/$2/" "$SRC/tests/data/decks/perforation_fem.toml" > "$4.toml"
  if [[ ${5:-} == sph ]]; then
    sed -i '/^name = "plate"/,/^spacing/ s/^method = "fem"/method = "sph"/' "$4.toml"
  elif [[ -n ${5:-} ]]; then
    sed -i "$5" "$4.toml"
  fi
  "$MPIEXEC" --oversubscribe -n "$3" "$HVI" run "$4.toml" --out "$4" > "$4.log" 2>&1 ||
    { tail -20 "$4.log"; echo "FAIL: $4 did not run to its end"; exit 1; }
}
run 100 30e-6 2 below
run 600 20e-6 2 above
run 300 16e-6 2 regularised_0.4 "$REGULARISED"
run 300 16e-6 2 regularised_0.3 "$REGULARISED; s/spacing = 0.4e-3/spacing = 0.3e-3/g"
run 100 30e-6 2 below_sph sph
run 600 20e-6 2 above_sph sph
run 600 20e-6 2 above_hybrid "$HYBRID"
"$PYTHON" - <<'PYTHON'
import csv, math
def metrics(folder):
    return {r["metric"]: r["value"] for r in csv.DictReader(open(folder + "/metrics.csv"))}
failures = []
def check(ok, what):
    print(("ok   " if ok else "FAIL ") + what)
    if not ok:
        failures.append(what)

below = {k: float(v) for k, v in metrics("below").items()}
check(below["perforated"] == 0, f"100 m/s: not perforated ({below['perforated']:g})")
check(below["target_pieces"] == 1, f"100 m/s: the plate is one piece ({below['target_pieces']:g})")
check(math.isnan(below["plug_mass"]), f"100 m/s: no plug ({below['plug_mass']:g})")
check(below["release_velocity"] > 0, f"100 m/s: the cylinder rebounds ({below['release_velocity']:.1f} m/s)")

above = {k: float(v) for k, v in metrics("above").items()}
m, v0, v_bl = 7850 * math.pi * 2e-3**2 * 6e-3, 600.0, 205.0
plug_hand = 2703 * math.pi * 2e-3**2 * 2e-3
plug, v_plug, v_r = above["plug_mass"], above["plug_velocity"], above["residual_velocity"]
check(above["perforated"] == 1, f"600 m/s: perforated ({above['perforated']:g})")
check(above["target_pieces"] >= 2, f"600 m/s: the plate is cut ({above['target_pieces']:g} pieces)")
check(0.6 < plug / plug_hand < 1.2, f"600 m/s: plug {plug * 1e6:.1f} mg = {plug / plug_hand:.2f} of pi r^2 T rho "
      f"= {plug_hand * 1e6:.1f} mg (0.6-1.2)")
check(v_plug > v_r, f"600 m/s: the plug ({v_plug:.0f} m/s) moves ahead of the cylinder ({v_r:.0f} m/s)")
bound = m * v0 / (m + plug)
check(v_r < bound, f"600 m/s: residual velocity {v_r:.1f} m/s below the momentum bound {bound:.1f} m/s")
recht_ipson = m / (m + plug) * math.sqrt(v0**2 - v_bl**2)
check(abs(v_r / recht_ipson - 1) < 0.05, f"600 m/s: residual velocity {v_r:.1f} m/s within 5 % of Recht-Ipson "
      f"{recht_ipson:.1f} m/s (v_bl {v_bl:.0f} m/s)")
coarse = {k: float(v) for k, v in metrics("regularised_0.4").items()}
fine = {k: float(v) for k, v in metrics("regularised_0.3").items()}
check(coarse["perforated"] == 1 and fine["perforated"] == 1, "300 m/s, regularised: perforated on 0.4 and 0.3 mm")
change = fine["residual_velocity"] / coarse["residual_velocity"] - 1
check(abs(change) < 0.03, f"300 m/s, regularised: residual velocity {coarse['residual_velocity']:.1f} m/s (0.4 mm), "
      f"{fine['residual_velocity']:.1f} m/s (0.3 mm): {100 * change:+.1f} % (within 3 %)")
sph = {k: float(v) for k, v in metrics("below_sph").items()}
check(sph["perforated"] == 0 and math.isnan(sph["plug_mass"]),
      f"SPH plate, 100 m/s: not perforated ({sph['perforated']:g}), no plug ({sph['plug_mass']:g})")
sph = {k: float(v) for k, v in metrics("above_sph").items()}
check(sph["perforated"] == 1, f"SPH plate, 600 m/s: perforated ({sph['perforated']:g})")
check(0.45 < sph["plug_mass"] / plug_hand < 1.2, f"SPH plate, 600 m/s: plug {sph['plug_mass'] * 1e6:.1f} mg = "
      f"{sph['plug_mass'] / plug_hand:.2f} of the hand value (0.45-1.2)")
check(sph["plug_velocity"] > sph["residual_velocity"],
      f"SPH plate, 600 m/s: the plug ({sph['plug_velocity']:.0f} m/s) ahead of the cylinder ({sph['residual_velocity']:.0f} m/s)")
hybrid = {k: float(v) for k, v in metrics("above_hybrid").items()}
check(hybrid["perforated"] == 1, f"hybrid plate, 600 m/s: perforated ({hybrid['perforated']:g})")
check(0.45 < hybrid["plug_mass"] / plug_hand < 1.2, f"hybrid plate, 600 m/s: plug {hybrid['plug_mass'] * 1e6:.1f} mg "
      f"= {hybrid['plug_mass'] / plug_hand:.2f} of the hand value (0.45-1.2)")
check(hybrid["plug_velocity"] > hybrid["residual_velocity"],
      f"hybrid plate, 600 m/s: the plug ({hybrid['plug_velocity']:.0f} m/s) ahead of the cylinder "
      f"({hybrid['residual_velocity']:.0f} m/s)")
if failures:
    raise SystemExit(f"{len(failures)} check(s) failed")
PYTHON
