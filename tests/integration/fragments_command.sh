#!/usr/bin/env bash
# `hvi fragments` (docs/design.md "Command line", docs/output.md "fragments_*.csv") on a generated point
# cloud with a known answer: lattice blocks of 125, 64 and 27 particles and a chain of 30, with
# different particle masses, plus 4 isolated particles (dust). Checks
#   - CSV input (x,y,z,mass,vx,vy,vz) on 1 and 2 ranks: exit 0, the table has the docs/output.md
#     columns, the four fragments largest first with their particle counts and masses, and the
#     same bytes on 1 and 2 ranks; the distribution CSV next to it (mass,count_greater_or_equal);
#     the summary names the fragments and the dust;
#   - the default output names <INPUT stem>_fragments.csv and <table stem>_distribution.csv;
#   - --method dbscan --min-points 3 finds the same fragments;
#   - an hvi-style .h5 (when h5py is installed) with /particles/smoothing_length: eps defaults to
#     1.2 x its median, and the table equals the CSV one;
#   - bad input exits with code 2 and says why: a malformed CSV line (with its line number), a bad
#     header, --min-points without dbscan, an unknown method, a CSV without --eps, an unknown input
#     type, an unwritable --csv.
#
# Usage (tests/CMakeLists.txt): bash fragments_command.sh HVI_EXE SOURCE_DIR WORK_DIR MPIEXEC
set -u
HVI=${1:?usage: fragments_command.sh HVI_EXE SOURCE_DIR WORK_DIR MPIEXEC}
WORK=${3:?work dir}
MPIEXEC=${4:?mpiexec}
PYTHON=/usr/bin/python3

rm -rf "$WORK" && mkdir -p "$WORK" && cd "$WORK" || exit 1

"$PYTHON" - <<'PYTHON' || exit 1
rows = []
def block(n, ox, m):
    for k in range(n):
        for j in range(n):
            for i in range(n):
                rows.append((ox + i, j, k, m, 1.0, 0.0, -2.0))
block(5, 0, 0.5)      # 125 x 0.5  = 62.5
block(4, 20, 1.0)     # 64 x 1.0   = 64
block(3, 40, 0.25)    # 27 x 0.25  = 6.75
for j in range(30):   # 30 x 0.125 = 3.75
    rows.append((60, j, 0, 0.125, 0.0, 3.0, 0.0))
for i in range(4):    # dust: 4 x 2 = 8
    rows.append((10 * i, -20, -20, 2.0, 0.0, 0.0, 0.0))
with open("cloud.csv", "w") as f:
    f.write("x,y,z,mass,vx,vy,vz\n")
    for r in rows:
        f.write(",".join(repr(float(v)) for v in r) + "\n")
with open("bad.csv", "w") as f:
    f.write("x,y,z,mass\n0,0,0,1\n1,0,0,1\n2,0,0,1\n3,zero,0,1\n")  # line 5 is bad
with open("header.csv", "w") as f:
    f.write("x,y,mass\n0,0,1\n")
PYTHON

fail=0
expect_ok() {  # expect_ok NAME COMMAND...: exit 0, output in NAME.log
  local name=$1 code=0
  shift
  "$@" >"$name.log" 2>&1 || code=$?
  if ((code != 0)); then
    cat "$name.log"
    echo "FAIL: $name: $* exited with $code"
    fail=1
  fi
}
expect_bad_input() {  # expect_bad_input NAME MESSAGE COMMAND...: exit 2 and MESSAGE in the output
  local name=$1 message=$2 code=0
  shift 2
  "$@" >"$name.log" 2>&1 || code=$?
  if ((code != 2)) || ! grep -qF -- "$message" "$name.log"; then
    cat "$name.log"
    echo "FAIL: $name: expected exit code 2 and '$message', got exit code $code"
    fail=1
  fi
}
check_table() {  # check_table TABLE: the known fragments
  "$PYTHON" - "$1" <<'PYTHON' || fail=1
import csv, os, sys
path = sys.argv[1]
rows = list(csv.reader(open(path)))
header = "fragment,particles,mass,x,y,z,vx,vy,vz,speed,kinetic_energy".split(",")
if rows[0] != header:
    sys.exit(f"FAIL: {path}: header {rows[0]}")
got = [(int(r[0]), int(r[1]), float(r[2])) for r in rows[1:]]
want = [(1, 64, 64.0), (2, 125, 62.5), (3, 27, 6.75), (4, 30, 3.75)]
if got != want:
    sys.exit(f"FAIL: {path}: fragments {got}, expected {want}")
v = [float(x) for x in rows[4][6:9]]
if v != [0.0, 3.0, 0.0] or float(rows[4][9]) != 3.0 or float(rows[4][10]) != 0.5 * 3.75 * 9.0:
    sys.exit(f"FAIL: {path}: velocity, speed or kinetic energy of the chain: {rows[4]}")
distribution = os.path.splitext(path)[0] + "_distribution.csv"
d = list(csv.reader(open(distribution)))
if d[0] != ["mass", "count_greater_or_equal"] or [int(r[1]) for r in d[1:]] != [1, 2, 3, 4]:
    sys.exit(f"FAIL: {distribution}: {d}")
PYTHON
}

expect_ok csv_1 "$MPIEXEC" --oversubscribe -n 1 "$HVI" fragments cloud.csv --eps 1.5 --csv one_rank.csv
check_table one_rank.csv
expect_ok csv_2 "$MPIEXEC" --oversubscribe -n 2 "$HVI" fragments cloud.csv --eps 1.5 --csv two_ranks.csv
check_table two_ranks.csv
cmp -s one_rank.csv two_ranks.csv || { echo "FAIL: the tables of 1 and 2 ranks differ"; fail=1; }
for word in "fragments: 4" "dust:      4 particles" "2 ranks"; do
  grep -qF "$word" csv_2.log || { cat csv_2.log; echo "FAIL: the summary does not say '$word'"; fail=1; }
done

expect_ok default_names "$HVI" fragments "$WORK/cloud.csv" --eps 1.5
check_table "$WORK/cloud_fragments.csv"

expect_ok dbscan "$MPIEXEC" --oversubscribe -n 2 "$HVI" fragments cloud.csv --method dbscan --eps 1.5 --min-points 3 \
  --csv dbscan.csv
check_table dbscan.csv

if "$PYTHON" -c 'import h5py' 2>/dev/null; then
  "$PYTHON" - <<'PYTHON' || exit 1
import csv
import h5py
import numpy as np
rows = np.array([[float(v) for v in r] for r in list(csv.reader(open("cloud.csv")))[1:]])
n = len(rows)
with h5py.File("output_000007.h5", "w") as f:
    f["/particles/id"] = np.arange(n, dtype=np.uint64) * 3 + 5
    f["/particles/position"] = rows[:, 0:3]
    f["/particles/mass"] = rows[:, 3]
    f["/particles/velocity"] = rows[:, 4:7]
    f["/particles/smoothing_length"] = np.full(n, 1.25)
    f["/particles/failed"] = np.zeros(n, dtype=np.uint8)
PYTHON
  expect_ok h5 "$MPIEXEC" --oversubscribe -n 2 "$HVI" fragments output_000007.h5
  check_table output_000007_fragments.csv
  cmp -s one_rank.csv output_000007_fragments.csv || { echo "FAIL: the .h5 and CSV tables differ"; fail=1; }
  grep -qF "1.2 x the median smoothing length" h5.log || { cat h5.log; echo "FAIL: eps not from h"; fail=1; }
else
  echo "h5py missing: the .h5 input is not checked"
fi

expect_bad_input bad_line "bad.csv:5: error: 'y': expected a number, got 'zero'" \
  "$MPIEXEC" --oversubscribe -n 2 "$HVI" fragments bad.csv --eps 1
expect_bad_input bad_header "header.csv:1: error: expected the header" "$HVI" fragments header.csv --eps 1
expect_bad_input min_points "'--min-points': only applies to --method dbscan" \
  "$HVI" fragments cloud.csv --eps 1.5 --min-points 3
expect_bad_input method "'--method': expected connectivity or dbscan, got 'kmeans'" \
  "$HVI" fragments cloud.csv --eps 1.5 --method kmeans
expect_bad_input no_eps "'--eps': is required for a CSV point cloud" "$HVI" fragments cloud.csv
expect_bad_input bad_eps "'--eps': expected a number, got 'wide'" "$HVI" fragments cloud.csv --eps wide
expect_bad_input input_type "unknown input type '.txt'" "$HVI" fragments cloud.txt --eps 1
expect_bad_input unwritable "cannot write" "$HVI" fragments cloud.csv --eps 1.5 --csv "$WORK/no/such/dir/table.csv"

((fail == 0)) && echo "OK: hvi fragments finds the known fragments from CSV and .h5 on 1 and 2 ranks"
exit $fail
