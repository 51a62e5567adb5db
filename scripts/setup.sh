#!/usr/bin/env bash
# Installs the Debian packages railcar needs, and only those that are missing.
# Idempotent; prints nothing when everything is already there.
set -euo pipefail

packages=(
  cmake g++ make            # toolchain
  gfortran                  # builds the independent Fortran transcription used as a cross-check test
  libeigen3-dev             # mass matrix, linear algebra
  libboost-dev              # Boost.DLL (header-only; used with std::filesystem)
  libtomlplusplus-dev       # assembly files
  libgtest-dev              # unit tests
  libbenchmark-dev          # bench/
  libcli11-dev              # the railcar command line (CLI11, header-only)
  gnuplot-nox               # railcar plot (PNG through its pngcairo terminal)
  nlohmann-json3-dev        # summary.json and every other JSON railcar reads or writes
  pybind11-dev python3-dev  # the Python module `railcar` (docs/python.md)
  python3-numpy             # histories returned to Python as arrays
  python3-pytest            # the Python tests, run by ctest
  python3-matplotlib        # the Python example's figure
  python3-distributed       # Dask sweeps (railcar.sweep(..., client=...))
  openmpi-bin libopenmpi-dev # mpirun -n N railcar sweep
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
[ ${#missing[@]} -eq 0 ] && exit 0

echo "setup: installing ${missing[*]}" >&2
if [ "$(id -u)" -eq 0 ]; then sudo=(); else sudo=(sudo); fi
export DEBIAN_FRONTEND=noninteractive
"${sudo[@]}" apt-get update -qq >/dev/null
"${sudo[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
