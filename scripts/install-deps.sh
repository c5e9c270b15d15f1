#!/usr/bin/env bash
# Installs the Debian 12 packages capsflow builds with, only those not yet present
# (idempotent: nothing is reinstalled or upgraded). Options: "mpi" adds OpenMPI, "paraview" ParaView
# (about 440 MB, for the test that opens snapshots with pvpython).
set -euo pipefail

packages=(
  build-essential cmake pkg-config git clang-format
  libeigen3-dev libtomlplusplus-dev libcli11-dev libfmt-dev
  libgtest-dev libgmock-dev libbenchmark-dev libomp-dev
  libhdf5-dev libhwy-dev liblbfgspp-dev
  pybind11-dev python3-dev python3-numpy python3-pytest python3-matplotlib python3-scipy python3-h5py
  python3-meshio
)
for option in "$@"; do
  case "$option" in
    mpi) packages+=(libopenmpi-dev openmpi-bin) ;;
    paraview) packages+=(paraview python3-paraview) ;;  # the snapshot test with ParaView's reader
    *) echo "install-deps: unknown option '$option' (allowed: mpi, paraview)" >&2; exit 2 ;;
  esac
done

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [[ ${#missing[@]} -eq 0 ]]; then
  exit 0
fi

echo "capsflow: installing missing Debian packages: ${missing[*]}" >&2
sudo_cmd=()
if [[ $(id -u) -ne 0 ]]; then sudo_cmd=(sudo); fi
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
