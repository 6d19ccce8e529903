#!/usr/bin/env bash
# Installs every Debian 12 package rbfnav's build, tests and tools need.
# Safe to run again: apt-get skips what is already installed.
set -euo pipefail
packages=(
  cmake g++ make
  libnanoflann-dev libtbb-dev libhwy-dev
  libgtest-dev libbenchmark-dev
  libcli11-dev nlohmann-json3-dev libyaml-cpp-dev libpng-dev
  pkg-config libcairo2-dev fonts-dejavu-core
  libopenmpi-dev openmpi-bin python3
  python3-dev python3-venv pybind11-dev python3-numpy python3-pytest python3-matplotlib
  clang libclang-rt-14-dev
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages already installed"
  exit 0
fi
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
echo "setup: installing ${missing[*]}"
$SUDO apt-get update -qq
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
