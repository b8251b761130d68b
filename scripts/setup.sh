#!/usr/bin/env bash
# Installs what hvsa needs on Debian 12 (as root), unpacks CGAL's meshes into
# data/cgal and builds the Release tree in build/release.
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(build-essential cmake libcgal-dev libcgal-demo libeigen3-dev libcli11-dev
          nlohmann-json3-dev libgtest-dev libbenchmark-dev libtbb-dev libgmp-dev libmpfr-dev
          libboost-dev libosmesa6-dev libpng-dev
          pybind11-dev python3-dev python3-numpy python3-pytest  # the Python module (python/) and its tests
          libocct-data-exchange-dev  # OpenCASCADE 7.6 for the STEP export (hvsa_step); pulls in the modeling toolkits
          occt-misc  # OpenCASCADE's sample meshes (/usr/share/opencascade/data/stl): real CAD tessellations for tests
          time  # /usr/bin/time -v for bench/run_scale.sh
          python3-distributed  # python3 -m hvsa.batch on Dask (its tests use python3-pytest)
          clang-14 libclang-rt-14-dev llvm-14)  # the last three for scripts/fuzz.sh (libFuzzer is in libclang-rt)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}" >&2
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

# CGAL's example meshes (fandisk, bunny00, mech-holes-shark, ...), from libcgal-demo.
if [ ! -f data/cgal/data/meshes/fandisk.off ]; then
  mkdir -p data/cgal
  tar -xzf /usr/share/doc/libcgal-dev/data.tar.gz -C data/cgal data/meshes
fi

jobs=$(nproc 2>/dev/null || echo 2)
cmake -S . -B build/release -DCMAKE_BUILD_TYPE=Release "$@" >/dev/null
cmake --build build/release -j "$jobs"
