#!/usr/bin/env bash
# build.sh: set up, configure and build linespace on Debian 12; `build.sh test` also runs the tests.
#
#   bash build.sh          install missing packages (as root) or print the apt-get line, make the
#                          Python environment build/venv (NVIDIA FLIP from PyPI), configure, build
#   bash build.sh test     the same, then run every test with ctest
#   bash build.sh bundle   the same, then make build/bundle, the self-contained OpenCL run for a GPU
#                          machine (gpu/bundle/README.md; about 10 minutes for the reference's answers)
#
# Every package is installed without its recommends, exactly as named here, so this list must hold
# everything a bare Debian 12 needs (checked by ../shared/tools/fresh-machine-check). Debian 12's
# OpenImageIO CMake config references the tools of openimageio-tools (iconvert, ...), so configure
# fails without them. The viewer (`linespace view`) needs GLFW, OpenGL and Dear ImGui; its test runs
# it under Xvfb (xvfb-run needs xauth) with Mesa's software OpenGL (libgl1-mesa-dri). The fuzz
# targets of CI (tests/fuzz/, docs/fuzzing.md) need clang with libFuzzer (clang-14, libfuzzer-14-dev).
# ccache lets a file that did not change compile once, in any checkout (CMakeLists.txt: LINESPACE_CCACHE).
set -euo pipefail
cd "$(dirname "$0")"

packages=(cmake g++ make libembree-dev libcgal-dev libgmp-dev libmpfr-dev libopenmesh-dev libopenimageio-dev
          openimageio-tools catch2 ocl-icd-opencl-dev opencl-headers pocl-opencl-icd nlohmann-json3-dev
          libcli11-dev libfmt-dev zlib1g-dev python3-matplotlib python3-venv
          libglfw3-dev libgl-dev libimgui-dev xvfb xauth libgl1-mesa-dri clang-14 libfuzzer-14-dev ccache)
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

# NVIDIA FLIP (the accuracy report's perceptual error) is not packaged by Debian: a virtual
# environment from Debian's own python3 holds it (PyPI's flip-evaluator, pinned).
flip_version=1.7
if [ ! -x build/venv/bin/flip ] || ! build/venv/bin/pip show -q flip-evaluator 2>/dev/null | grep -qx "Version: $flip_version" ; then
  echo "build.sh: installing flip-evaluator $flip_version into build/venv"
  mkdir -p build
  /usr/bin/python3 -m venv build/venv
  # Without PyPI (offline, or TLS to it not verifiable) everything else still works: the accuracy
  # report's `flip` stays null with a warning, and the FLIP test skips (fails under CI).
  if ! build/venv/bin/pip install -q --disable-pip-version-check "flip-evaluator==$flip_version"; then
    echo "build.sh: warning: flip-evaluator could not be installed from PyPI; the accuracy report" \
         "will have no FLIP column until build.sh runs again with PyPI reachable" >&2
  fi
fi

jobs=$(nproc 2>/dev/null || echo 2)
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j "$jobs"

if [ "${1:-}" = "test" ]; then
  ctest --test-dir build --output-on-failure -j "$jobs"
elif [ "${1:-}" = "bundle" ]; then
  bash gpu/bundle/make.sh --build build build/bundle
fi
