#!/usr/bin/env bash
# Installs what the whole test suite needs on a fresh Debian bookworm machine:
# the three DEM hosts with their development files, a C/C++ toolchain and
# libclang (bindgen header check), liggghts-doc and lammps-examples (their
# tutorials and examples are the regression decks of scripts/host-examples.sh). Only missing packages are installed.
set -euo pipefail

packages=(
  build-essential clang libclang-dev
  liggghts libliggghts-dev libopenmpi-dev openmpi-bin
  liggghts-doc
  yade libboost-python1.74-dev libboost-serialization1.74-dev libeigen3-dev
  lammps liblammps-dev lammps-examples
  python3-dev libpython3.11-dev
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -gt 0 ]; then
  echo "installing: ${missing[*]}"
  SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq "${missing[@]}" >/dev/null
fi
# LAMMPS's full C++ headers (liblammps-dev ships only part of them), from
# the source package of the installed version (docs/lammps.md, Build)
bash "$(dirname "$0")/lammps-headers.sh" >/dev/null
echo "dependencies present"
