#!/usr/bin/env bash
# Installs the Debian packages cablenet builds and tests with (skips what is present).
set -euo pipefail
#   scripts/install-deps.sh          what building, running and testing need
#   scripts/install-deps.sh fuzz     and clang with its sanitizer runtimes (scripts/fuzz.sh)
packages=(cmake g++ make libeigen3-dev libsuitesparse-dev nlohmann-json3-dev catch2 python3-matplotlib python3-numpy python3-jsonschema
          openmpi-bin libopenmpi-dev                                   # studies under mpirun (docs/studies.md)
          python3-vtk9                                                 # the VTK output's test (tests/vtk)
          pybind11-dev python3-pybind11 python3-dev python3-pytest)  # the Python module (docs/python.md)
[ "${1:-}" != fuzz ] || packages+=(clang libclang-rt-14-dev)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq "${missing[@]}"
fi
