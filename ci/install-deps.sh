#!/usr/bin/env bash
# Installs every Debian 12 package Nusselt needs to build, test and run (as root, or via sudo).
set -euo pipefail
packages=(
  build-essential cmake ninja-build git pkg-config clang libclang-rt-14-dev clang-format
  libgtest-dev libgmock-dev libbenchmark-dev
  libembree-dev libtbb-dev libopenexr-dev libstb-dev libpugixml-dev libtinyobjloader-dev zlib1g-dev
  libcli11-dev nlohmann-json3-dev libboost-math-dev
  pybind11-dev python3 python3-dev python3-numpy python3-matplotlib python3-pytest
  python3-pip python3-venv python3-setuptools python3-wheel python3-build
  chromium valgrind
)
sudo=""
[ "$(id -u)" = 0 ] || sudo="sudo"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${packages[@]}" > /tmp/nusselt-apt.log 2>&1 ||
  { tail -50 /tmp/nusselt-apt.log; exit 1; }
echo "ci/install-deps.sh: ${#packages[@]} packages installed"
