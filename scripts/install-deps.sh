#!/usr/bin/env bash
# Installs segwave's build and run dependencies from Debian's packages when any is missing.
set -euo pipefail
packages=(build-essential cmake pkg-config libeigen3-dev libsuitesparse-dev libcli11-dev
          libtomlplusplus-dev nlohmann-json3-dev libgtest-dev libbenchmark-dev
          libopenblas0-serial python3-matplotlib python3-numpy
          libcgns-dev cgns-convert pybind11-dev python3-dev python3-pytest python3-vtk9
          clang libclang-rt-14-dev)  # the last two: the fuzz preset (libFuzzer)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "install-deps: installing ${missing[*]}"
  SUDO=""
  [[ $(id -u) -ne 0 ]] && SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
