#!/usr/bin/env bash
# hvi convert (docs/convert.md): an LS-DYNA keyword deck runs as the hvi deck it describes.
#   1. FE: a steel sphere (plastic kinematic, *MAT_003) at 400 m/s on a plate clamped at two edges,
#      in penalty contact with 10 % damping, one-point elements with stiffness hourglass control.
#      The TOML deck runs 6 us on 2 ranks; its initial mesh is written as keyword cards
#      (tests/support/keyword_geometry.py, fixed format, in mm) under a keyword deck in mm-ms-kg
#      units (GPa, kg/mm^3) that *INCLUDEs them, with *SET_NODE_LIST / *BOUNDARY_SPC_SET clamps,
#      *CONTACT_AUTOMATIC_SURFACE_TO_SURFACE, *HOURGLASS, *INITIAL_VELOCITY_GENERATION.
#      `hvi convert --units mm-ms-kg` and a run on 2 ranks must give the same final state: every
#      node's position and velocity the same bits as the TOML run's (the same mesh in the same
#      order, the same constants in SI).
#   2. SPH: a Taylor bar of Johnson-Cook copper (*MAT_JOHNSON_COOK with its damage, *EOS_GRUNEISEN)
#      on a *RIGIDWALL_PLANAR, particles as *ELEMENT_SPH in free (comma) format, *SECTION_SPH with
#      CSLH and SPHINI, the velocity on a *SET_PART_LIST. After 10 us the converted run's particles
#      must be where the TOML run's are to 1e-9 of the bar's length, and the bar as short: the only
#      difference is each particle's own spacing for its wall contact (the cube root of its volume
#      against the cylindrical distribution's cell edges), measured 0 here: the bits agree.
#   3. Bad keyword files: exit code 2, no deck written, and a message naming the file, the line and
#      (in a fixed-width card) the column, the keyword and the field: an unsupported option of a
#      known keyword, a malformed number, an undefined id, a missing or self-including *INCLUDE, the
#      long format, an unsupported keyword variant, no end time, two friction coefficients, a node
#      set hvi's regions cannot express, a degenerate hexahedron, an unknown --units. An unknown
#      keyword is a warning with its line (part 1).
# Usage (tests/CMakeLists.txt): bash convert_lsdyna.sh HVI_EXE SOURCE_DIR WORK_DIR MPIEXEC
set -u
HVI=${1:?usage: convert_lsdyna.sh HVI_EXE SOURCE_DIR WORK_DIR MPIEXEC}
SRC=${2:?source dir}
WORK=${3:?work dir}
MPIEXEC=${4:?mpiexec}
PYTHON=/usr/bin/python3
rm -rf "$WORK" && mkdir -p "$WORK" && cd "$WORK" || exit 1
source "$SRC/tests/support/integration.sh"
export OMPI_MCA_odls_base_sigkill_timeout=0

run2() { "$MPIEXEC" --oversubscribe -n 2 "$HVI" "$@"; }

# compare A.h5 B.h5 GROUP TOLERANCE: the largest difference of positions and velocities of the rows
# matched by id, relative to the largest extent; prints it and fails above TOLERANCE.
compare() {
  "$PYTHON" - "$@" <<'PY'
import sys, h5py, numpy as np
a, b, group, tol = sys.argv[1], sys.argv[2], sys.argv[3], float(sys.argv[4])
key = {"mesh": ("node_id", "node_position", "node_velocity"), "particles": ("id", "position", "velocity")}[group]
def rows(path):
    with h5py.File(path, "r") as f:
        order = np.argsort(f[group][key[0]][()])
        return f[group][key[1]][()][order], f[group][key[2]][()][order]
xa, va = rows(a)
xb, vb = rows(b)
if xa.shape != xb.shape:
    sys.exit("different sizes: %s against %s" % (xa.shape, xb.shape))
extent = np.ptp(xa, axis=0).max()
dx = np.abs(xa - xb).max() / extent
dv = np.abs(va - vb).max() / max(np.abs(va).max(), 1e-30)
length = (np.ptp(xa[:, 2]), np.ptp(xb[:, 2]))
print("   %d rows, largest position difference %.3e of the extent, velocity %.3e; z extent %.6f / %.6f mm"
      % (len(xa), dx, dv, length[0] * 1e3, length[1] * 1e3))
sys.exit(0 if dx <= tol and dv <= max(tol, 1e-300) * 1e3 else 1)
PY
}

# ---------------------------------------------------------------- 1. FE sphere on plate
cat >sphere_plate.toml <<TOML
[run]
end_time = 6e-6
[output]
interval = 6e-6
[[material]]
name = "steel"
include = "$SRC/decks/materials/steel_plastic_kinematic.toml"
[[body]]
name = "sphere"
material = "steel"
method = "fem"
spacing = 1e-3
hourglass = { kind = "stiffness", coefficient = 0.05 }
shape = { kind = "sphere", radius = 5e-3, center = [0, 0, 5.5e-3] }
velocity = [0, 0, -400]
[[body]]
name = "plate"
material = "steel"
method = "fem"
spacing = 1e-3
hourglass = { kind = "stiffness", coefficient = 0.05 }
shape = { kind = "box", min = [-15e-3, -15e-3, -6e-3], max = [15e-3, 15e-3, 0] }
[[contact]]
bodies = ["sphere", "plate"]
damping = 0.1
[[boundary]]
body = "plate"
region = { kind = "box", min = [-1, -1, -1], max = [-14.9e-3, 1, 1] }
fix = ["x", "y", "z"]
[[boundary]]
body = "plate"
region = { kind = "box", min = [14.9e-3, -1, -1], max = [1, 1, 1] }
fix = ["x", "y", "z"]
TOML
run2 run sphere_plate.toml --out toml_fe >toml_fe.log 2>&1 || fail "the TOML sphere-plate deck failed: $(tail -3 toml_fe.log)"
"$PYTHON" "$SRC/tests/support/keyword_geometry.py" toml_fe/output_000000.h5 sphere_plate_mesh.k --length-exp -3 --free \
  --node-set 1:-1,-14.9e-3,-1,1,-1,1 --node-set 2:14.9e-3,1,-1,1,-1,1 || fail "cannot write the mesh cards"
cat >sphere_plate.k <<'K'
*KEYWORD
$ a steel sphere on a clamped plate, in mm, ms, kg (GPa)
*TITLE
sphere on plate
*CONTROL_TERMINATION
$   ENDTIM
     0.006
*DATABASE_BINARY_D3PLOT
$       DT
     0.006
*PART
sphere
$      PID     SECID       MID     EOSID      HGID
         1         1         1         0         1
*PART
plate
         2         1         1         0         1
*SECTION_SOLID
$    SECID    ELFORM
         1         1
*HOURGLASS
$     HGID       IHQ        QM
         1         4      0.05
*MAT_PLASTIC_KINEMATIC
$      MID        RO         E        PR      SIGY      ETAN      BETA
         1    7.8e-6     210.0      0.33       1.0       0.0       1.0
*INITIAL_VELOCITY_GENERATION
$       ID      STYP     OMEGA        VX        VY        VZ
         1         2       0.0       0.0       0.0    -400.0
       0.0       0.0       0.0       0.0       0.0       0.0
*CONTACT_AUTOMATIC_SURFACE_TO_SURFACE
$     SSID      MSID     SSTYP     MSTYP
         1         2         3         3
$       FS        FD        DC        VC       VDC
       0.0       0.0       0.0       0.0      10.0
*BOUNDARY_SPC_SET
$     NSID       CID      DOFX      DOFY      DOFZ
         1         0         1         1         1
         2         0         1         1         1
*DATABASE_GLSTAT
       0.1
*INCLUDE
sphere_plate_mesh.k
*END
K
"$HVI" convert sphere_plate.k --out converted/sphere_plate.toml --units mm-ms-kg >convert_fe.log 2>&1 ||
  fail "hvi convert of the FE deck failed: $(cat convert_fe.log)"
grep -q "warning: \*DATABASE_GLSTAT is not converted" convert_fe.log ||
  fail "no warning for the unknown keyword *DATABASE_GLSTAT: $(cat convert_fe.log)"
grep -q "sphere_plate.k:40: warning" convert_fe.log || fail "the warning does not name the line: $(cat convert_fe.log)"
# On 2 ranks (each reads, rank 0 writes) the same files.
run2 convert sphere_plate.k --out converted_np2/sphere_plate.toml --units mm-ms-kg >convert_fe_np2.log 2>&1 ||
  fail "hvi convert on 2 ranks failed: $(cat convert_fe_np2.log)"
for file in sphere_plate.toml sphere_plate_sphere.k sphere_plate_plate.k; do
  cmp -s "converted/$file" "converted_np2/$file" || fail "hvi convert on 2 ranks wrote another $file"
done
run2 run converted/sphere_plate.toml --out converted_fe >converted_fe.log 2>&1 ||
  fail "the converted FE deck failed: $(tail -5 converted_fe.log)"
echo "== FE sphere on plate (TOML against converted keyword deck, 2 ranks)"
compare toml_fe/output_000001.h5 converted_fe/output_000001.h5 mesh 0 || fail "the converted FE run differs"

# ---------------------------------------------------------------- 2. SPH Taylor bar
taylor_deck() {  # taylor_deck SHAPE: the bar at 190 m/s on the wall, 80 us
  cat <<TOML
[run]
end_time = 80e-6
[output]
interval = 80e-6
[[material]]
name = "copper"
include = "$SRC/decks/materials/ofhc_copper_jc.toml"
[[body]]
name = "bar"
material = "copper"
spacing = 0.8e-3
$1
velocity = [0, 0, -190]
[[wall]]
point = [0, 0, 0]
normal = [0, 0, 1]
TOML
}
taylor_deck 'shape = { kind = "cylinder", radius = 3.81e-3, length = 25.4e-3, base = [0, 0, 0], axis = [0, 0, 1] }
distribution = "cylindrical"' >taylor.toml
run2 run taylor.toml --out toml_sph --max-steps 0 >toml_sph0.log 2>&1 || fail "the TOML Taylor deck failed: $(tail -3 toml_sph0.log)"
"$PYTHON" "$SRC/tests/support/keyword_geometry.py" toml_sph/output_000000.h5 taylor_particles.k --free \
  --particle-csv taylor_particles.csv --density 8960 || fail "cannot write the particle cards"
run2 run taylor.toml --out toml_sph >toml_sph.log 2>&1 || fail "the TOML Taylor deck failed: $(tail -3 toml_sph.log)"
taylor_deck 'shape = { kind = "particle_file", file = "taylor_particles.csv" }' >taylor_from_file.toml
run2 run taylor_from_file.toml --out toml_file >toml_file.log 2>&1 || fail "the particle-file deck failed: $(tail -3 toml_file.log)"
cat >taylor.k <<'K'
*KEYWORD
*CONTROL_TERMINATION
80e-6
*DATABASE_BINARY_D3PLOT
80e-6
*PART
bar
1,1,1,1
*SECTION_SPH
$ SECID, CSLH, HMIN, HMAX, SPHINI
1,1.3,,,1.04e-3
*MAT_JOHNSON_COOK_TITLE
OFHC copper (Johnson & Cook 1985)
$ MID, RO, G, E, PR
1,8960,46e9,,0.34
$ A, B, N, C, M, TM, TR, EPSO
90e6,292e6,0.31,0.025,1.09,1356,293,1.0
$ CP, PC, SPALL, IT, D1, D2, D3, D4
383,,,,0.54,4.89,-3.03,0.014
$ D5
1.12
*EOS_GRUNEISEN
$ EOSID, C, S1, S2, S3, GAMAO, A
1,3940,1.489,,,2.02,0.47
*SET_PART_LIST
7
1
*INITIAL_VELOCITY_GENERATION
7,1,0,0,0,-190
0,0,0,0,0,0
*RIGIDWALL_PLANAR
0
0,0,0,0,0,1,0
*INCLUDE
taylor_particles.k
*END
K
"$HVI" convert taylor.k --out converted/taylor.toml >convert_sph.log 2>&1 || fail "hvi convert of the SPH deck failed: $(cat convert_sph.log)"
run2 run converted/taylor.toml --out converted_sph >converted_sph.log 2>&1 ||
  fail "the converted SPH deck failed: $(tail -5 converted_sph.log)"
echo "== SPH Taylor bar: the converted keyword deck against the TOML deck of the same particles (2 ranks)"
compare toml_file/output_000001.h5 converted_sph/output_000001.h5 particles 0 || fail "the converted SPH run differs"
echo "== ... and against the TOML deck of the cylindrical distribution"
"$PYTHON" - toml_sph/output_000001.h5 converted_sph/output_000001.h5 <<'PY' || fail "the converted bar deforms differently"
import sys, h5py, numpy as np
def shape(path):
    with h5py.File(path, "r") as f:
        x = f["particles/position"][()]
    foot = 2 * np.hypot(x[x[:, 2] < 0.8e-3, 0], x[x[:, 2] < 0.8e-3, 1]).max()
    return np.ptp(x[:, 2]), foot
(l0, f0), (l1, f1) = shape(sys.argv[1]), shape(sys.argv[2])
print("   length %.4f / %.4f mm (%+.2e), foot %.4f / %.4f mm (%+.2e)" % (l0 * 1e3, l1 * 1e3, l1 / l0 - 1, f0 * 1e3, f1 * 1e3, f1 / f0 - 1))
sys.exit(0 if abs(l1 / l0 - 1) < 1e-3 and abs(f1 / f0 - 1) < 5e-3 else 1)
PY

# ---------------------------------------------------------------- 3. bad keyword files
# expect_error NAME PATTERN [ARGS...]: hvi convert NAME.k exits 2 with PATTERN (grep -E) in its
# message and writes no deck.
expect_error() {
  local name=$1 pattern=$2
  shift 2
  local code=0
  "$HVI" convert "$name.k" --out "bad/$name.toml" "$@" >"$name.log" 2>&1 || code=$?
  if ((code != 2)); then
    fail "$name: exit code $code, expected 2: $(cat "$name.log")"
  elif ! grep -qE -- "$pattern" "$name.log"; then
    fail "$name: the message does not match '$pattern': $(cat "$name.log")"
  elif [[ -e bad/$name.toml ]]; then
    fail "$name: a deck was written"
  else
    echo "   $name: $(head -1 "$name.log")"
  fi
}
# from_fe NAME SED: the FE deck with one change.
from_fe() { sed "$2" sphere_plate.k >"$1.k"; }
echo "== bad keyword files"
from_fe kinematic_hardening '26s/       1.0$/       0.0/'
expect_error kinematic_hardening '^kinematic_hardening\.k:26:61: error: .\*MAT_PLASTIC_KINEMATIC BETA.: hvi hardens isotropically'
from_fe bad_number '26s/     210.0/     2x0.0/'
expect_error bad_number "^bad_number\.k:26:21: error: .\*MAT_PLASTIC_KINEMATIC E.: expected a number, got '2x0.0'"
from_fe undefined_material '14s/         1         1         1         0         1/         1         1         9         0         1/'
expect_error undefined_material '^undefined_material\.k:14:.*\*PART MID.: material 9 is not defined'
from_fe missing_include 's/^sphere_plate_mesh.k$/no_such_mesh.k/'
expect_error missing_include "^missing_include\.k:43: error: cannot read the keyword file '.*no_such_mesh.k'"
from_fe self_include 's/^sphere_plate_mesh.k$/self_include.k/'
expect_error self_include "self_include\.k' includes itself"
from_fe long_format '1s/.*/*KEYWORD LONG=Y/'
expect_error long_format '^long_format\.k:1: error: .\*KEYWORD.: the long \(20-column\) format is not supported'
from_fe unsupported_contact 's/^\*CONTACT_AUTOMATIC_SURFACE_TO_SURFACE$/*CONTACT_ERODING_SURFACE_TO_SURFACE/'
expect_error unsupported_contact '^unsupported_contact\.k:31: error: .\*CONTACT_ERODING_SURFACE_TO_SURFACE.: is not supported'
from_fe no_termination '/^\*CONTROL_TERMINATION$/,+2d'
expect_error no_termination '\*CONTROL_TERMINATION.: is missing: hvi needs an end time'
from_fe friction_pair '35s/       0.0       0.0/       0.3       0.2/'
expect_error friction_pair '^friction_pair\.k:35:11: error: .\*CONTACT_AUTOMATIC_SURFACE_TO_SURFACE FD.: hvi.s friction has one coefficient'
# A node set that is not the nodes of a box: the clamp's set without one of its nodes.
sed '/^\*SET_NODE_LIST$/{n;n;s/^\( *[0-9]*\)/         0/}' sphere_plate_mesh.k >holed_mesh.k
from_fe not_a_box 's/^sphere_plate_mesh.k$/holed_mesh.k/'
expect_error not_a_box '^not_a_box\.k:38:1: error: .\*BOUNDARY_SPC_SET NSID.: node set 1 is not the nodes of a box in part 2'
sed 's/^\(\*ELEMENT_SOLID\)$/\1/; /^\*ELEMENT_SOLID$/{n;s/^\([0-9]*,[0-9]*\),\([0-9]*\),[0-9]*,/\1,\2,\2,/}' sphere_plate_mesh.k >wedge_mesh.k
from_fe wedge 's/^sphere_plate_mesh.k$/wedge_mesh.k/'
expect_error wedge '^wedge_mesh\.k:[0-9]+:.*\*ELEMENT_SOLID N1.: element 1 repeats a node'
expect_error sphere_plate "^command line: error: '--units': unknown unit system 'furlongs'" --units furlongs

finish "hvi convert: the keyword decks run as their TOML decks"
