#!/usr/bin/env bash
# FXRIP's numerical validation (thesis 5.5.3, Fig. 5.21; issue 19): runs
# tests/bench/fxrip/surrogate_oblique_60.toml (the surrogate at 800 m/s and 60 degrees on 10.5 mm
# MARS 300), renders its field outputs as radiographs with hvi radiograph (beam along y, normal to
# the plane of obliquity; 1 % noise; the plate left out with --mu 1=0), tracks the surrogate's
# remainder with FXRIP (PMA, NR, NR+) from 20 us on and compares, frame by frame, FXRIP's rotation
# since 20 us and its velocity with the simulation's (the principal axis and centre of the surrogate's
# projected mass, hvi radiograph's truth). Writes OUT/errors.csv and OUT/rotation_error.png (the
# error against time for each method, as the thesis's Fig. 5.21) and prints the table.
# About 5 minutes on 2 cores. Figures in docs/fxrip.md "Validation on an oblique impact".
#
# Usage: scripts/fxrip_validation.sh [OUT (default out/fxrip_validation)] [RANKS (default 2)]
#        (SKIP_RUN=1: reuse OUT/run from an earlier call)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
out=${1:-$root/out/fxrip_validation}
ranks=${2:-2}
hvi=${HVI:-$root/build/hvi}
python=/usr/bin/python3
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
mkdir -p "$out"
SECONDS=0
[[ ${SKIP_RUN:-0} == 1 && -f $out/run/output_000010.h5 ]] ||
  mpirun -n "$ranks" "$hvi" run "$root/tests/bench/fxrip/surrogate_oblique_60.toml" --out "$out/run" >"$out/run.log" 2>&1
echo "fxrip_validation: the impact ran in ${SECONDS} s on $ranks ranks"
"$hvi" radiograph "$out/run" --out "$out/radiographs" --beam y --size 1000,500 --noise 0.01 --mu 1=0 >"$out/radiograph.log"
# FXRIP tracks a rigid remainder: from the first frame after the impact (20 us; frame 0 is the
# surrogate before it touches, and it bends in the first 20 us), as the thesis's radiographs of the
# remainder are.
"$python" - "$out/radiographs/sequence.json" "$out/radiographs/after_impact.json" <<'PY'
import json, sys
seq = json.load(open(sys.argv[1]))
seq["frames"] = seq["frames"][1:]
seq["truth"]["frames"] = seq["truth"]["frames"][1:]
json.dump(seq, open(sys.argv[2], "w"), indent=1)
PY
pick=$("$python" -c 'import json,sys; c=json.load(open(sys.argv[1]))["truth"]["frames"][0]["bodies"][0]["centre_px"]; print("%d,%d" % tuple(c))' \
  "$out/radiographs/after_impact.json")
"$python" "$root/scripts/fxrip/fxrip.py" track --sequence "$out/radiographs/after_impact.json" --pick "$pick" \
  --method pma nr nrplus --out "$out/track.csv" >"$out/track.log"
"$python" - "$out/radiographs/after_impact.json" "$out/track.csv" "$out" <<'PY'
import csv, json, math, sys
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
seq = json.load(open(sys.argv[1]))
truth = seq["truth"]["frames"]
px = seq["pixel_scale"]
angle = [f["bodies"][0]["angle_deg"] - truth[0]["bodies"][0]["angle_deg"] for f in truth]
centre = [f["bodies"][0]["centre_px"] for f in truth]
rows = list(csv.DictReader(open(sys.argv[2])))
table = []
for row in rows:
    a, b = int(row["frame_a"]), int(row["frame_b"])
    dt = truth[b]["time"] - truth[a]["time"]
    v_true = ((centre[b][0] - centre[a][0]) * px / dt, -(centre[b][1] - centre[a][1]) * px / dt)
    dv = math.hypot(float(row["vx"]) - v_true[0], float(row["vy"]) - v_true[1]) / math.hypot(*v_true)
    table.append({"method": row["method"], "time_us": truth[b]["time"] * 1e6, "truth_deg": angle[b],
                  "fxrip_deg": float(row["angle_deg"]), "error_deg": float(row["angle_deg"]) - angle[b],
                  "speed_truth": math.hypot(*v_true), "speed_fxrip": float(row["speed"]), "velocity_error": dv})
with open(sys.argv[3] + "/errors.csv", "w", newline="") as f:
    w = csv.DictWriter(f, fieldnames=list(table[0]))
    w.writeheader()
    for t in table:
        w.writerow({k: (f"{v:.6g}" if isinstance(v, float) else v) for k, v in t.items()})
print("method  t (us)  truth (deg)  FXRIP (deg)  error (deg)  speed truth / FXRIP (m/s)  velocity error")
for t in table:
    print("%-7s %6.0f %12.2f %12.2f %12.2f %12.1f / %-8.1f %8.2f %%" % (t["method"], t["time_us"], t["truth_deg"],
          t["fxrip_deg"], t["error_deg"], t["speed_truth"], t["speed_fxrip"], 100 * t["velocity_error"]))
plt.figure(figsize=(6, 3.6))
for method, style in (("pma", "o-"), ("nr", "s-"), ("nrplus", "^--")):
    ts = [t for t in table if t["method"] == method]
    plt.plot([t["time_us"] for t in ts], [t["error_deg"] for t in ts], style, label={"nrplus": "NR+"}.get(method, method.upper()))
plt.axhline(0, color="grey", lw=0.5)
plt.xlabel("time (us)")
plt.ylabel("rotation error (deg)")
plt.title("FXRIP on hvi radiographs: surrogate, 800 m/s, 60 deg")
plt.xlim(left=0)
plt.legend()
plt.tight_layout()
plt.savefig(sys.argv[3] + "/rotation_error.png", dpi=120)
PY
echo "fxrip_validation: $out/errors.csv, $out/rotation_error.png (${SECONDS} s in all)"
