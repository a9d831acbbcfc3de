#!/usr/bin/env bash
# Installs the Debian 12 packages sixdof needs, only those that are missing.
set -euo pipefail
pkgs=(build-essential cmake pkg-config libeigen3-dev libtbb-dev libhdf5-dev libdeflate-dev libcli11-dev
      libpugixml-dev libtomlplusplus-dev libgtest-dev)
pkgs+=(liberfa-dev)  # ERFA: time scales, IAU-76/80 Earth orientation, Sun/Moon ephemeris (orbital cases)
pkgs+=(chromium)     # headless browser for the HTML report tests (tests/report; wheel_cdp.py drives it with python3 alone)
pkgs+=(libopenmpi-dev openmpi-bin)  # optional for the build; batches under mpirun and their tests
pkgs+=(python3-h5py python3-numpy)  # tests/batch/store_layout_h5py.py reads the store as analysts do
pkgs+=(pybind11-dev python3-dev python3-pytest)  # the Python module (optional for the build; docs/python.md) and its tests
pkgs+=(python3-matplotlib)  # examples/python: the plots (the tests do not need it)
pkgs+=(nlohmann-json3-dev)  # JSON output of `ic --format json` and `bench --json`
pkgs+=(librandom123-dev)   # Philox4x32-10 counter-based generator (sweeps/philox.hpp)
pkgs+=(clang libclang-rt-14-dev)  # scripts/sanitize.sh and scripts/fuzz.sh: ASan + UBSan builds, libFuzzer
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "installing: ${missing[*]}"
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
