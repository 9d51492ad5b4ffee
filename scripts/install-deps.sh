#!/usr/bin/env bash
# Installs every Debian package cdem needs to build, test and plot (and nothing else).
set -euo pipefail
PACKAGES=(
  g++ cmake ninja-build make pkg-config
  libyaml-cpp-dev libcli11-dev libfmt-dev nlohmann-json3-dev libnanoflann-dev libeigen3-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libgmsh-dev libcgal-dev
  libopenmpi-dev openmpi-bin  # MPI ranks (CMake option CDEM_MPI, on by default)
  clang libclang-rt-dev   # scripts/fuzz.sh: libFuzzer (libclang-rt is only recommended by clang)
  libomp-dev              # scripts/fuzz.sh too: clang's omp.h and libomp (GCC's builds use libgomp)
  python3 python3-numpy python3-matplotlib python3-vtk9 python3-yaml   # python3-yaml: scripts/transfer_report.py
)
missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  echo "install-deps: installing ${missing[*]}" >&2
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
