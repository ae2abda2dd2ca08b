#!/usr/bin/env bash
# build.sh: set up, configure and build linespace on Debian 12; `build.sh test` also runs the tests.
#
#   bash build.sh          install missing packages (as root) or print the apt-get line, configure, build
#   bash build.sh test     the same, then run every test with ctest
set -euo pipefail
cd "$(dirname "$0")"

packages=(cmake g++ make libembree-dev libcgal-dev libgmp-dev libmpfr-dev libopenmesh-dev libopenimageio-dev
          catch2 ocl-icd-opencl-dev opencl-headers pocl-opencl-icd nlohmann-json3-dev libcli11-dev libfmt-dev
          python3-matplotlib)
missing=()
for p in "${packages[@]}"; do
  dpkg -s "$p" >/dev/null 2>&1 || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  if [ "$(id -u)" -eq 0 ]; then
    echo "build.sh: installing ${missing[*]}"
    apt-get update -q
    DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends "${missing[@]}"
  else
    echo "build.sh: missing Debian packages; run as root:" >&2
    echo "  apt-get install ${missing[*]}" >&2
    exit 1
  fi
fi

jobs=$(nproc 2>/dev/null || echo 2)
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j "$jobs"

if [ "${1:-}" = "test" ]; then
  ctest --test-dir build --output-on-failure -j "$jobs"
fi
