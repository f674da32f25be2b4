#!/usr/bin/env bash
# Installs everything hvi needs to build, test and run on Debian 12 (bookworm), from Debian's own
# packages. Idempotent: when every package is already installed it does nothing (no apt, no network),
# so it is cheap to run before every build. Runs apt as root directly, otherwise through sudo.
#
# Usage: scripts/install-deps.sh
set -euo pipefail

packages=(
  # toolchain and build
  build-essential cmake pkg-config git
  # libraries hvi links against (CMakeLists.txt)
  petsc-dev libopenmpi-dev openmpi-bin libhdf5-openmpi-dev libmetis-dev libeigen3-dev libtomlplusplus-dev
  zlib1g-dev
  # test framework
  libgtest-dev libgmock-dev
  # used by the tests and scripts (reading HDF5 output, plots)
  python3-h5py python3-numpy python3-matplotlib python3-opencv
  # FXRIP's window (scripts/fxrip/gui.py) and its test under a virtual X server; xvfb-run needs
  # xauth, only a recommendation of xvfb (a fresh Debian 12 has none: every xvfb-run failed there)
  python3-tk xvfb xauth
  # ParaView: scripts/render.py (pvpython is in python3-paraview) and the tests that open the
  # output with it; Mesa's software OpenGL for rendering under Xvfb; PIL to read pictures back
  paraview python3-paraview libgl1-mesa-dri libglx-mesa0 python3-pil
  # the parsers' fuzz targets (tests/fuzz: libFuzzer with clang)
  clang libclang-rt-14-dev
)

missing=()
for package in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${Status}' "$package" 2>/dev/null || true)
  [[ $status == "install ok installed" ]] || missing+=("$package")
done

if ((${#missing[@]} == 0)); then
  echo "install-deps: all ${#packages[@]} packages are already installed"
  exit 0
fi

if [[ $(id -u) -eq 0 ]]; then
  as_root=()
elif command -v sudo >/dev/null 2>&1; then
  as_root=(sudo)
else
  echo "install-deps: need root to install ${missing[*]}; run as root or install sudo" >&2
  exit 1
fi

echo "install-deps: installing ${missing[*]}"
"${as_root[@]}" env DEBIAN_FRONTEND=noninteractive apt-get update
"${as_root[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends "${missing[@]}"
echo "install-deps: done"
