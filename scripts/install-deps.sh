#!/usr/bin/env bash
# Installs the Debian 12 packages telenano needs. Run as root.
#   install-deps.sh            what building and running the telenano command and
#                              `import telenano` (the Python API) need
#   install-deps.sh --tests    plus what the test suite needs (GoogleTest and Google
#                              Benchmark, clang for the fuzzers, clang-format for the
#                              style check, gwyddion for the
#                              converter-bridge tests and its library for the
#                              blind tip's comparison, debootstrap for the fresh-install check)
# Checked on a fresh Debian 12 minbase by scripts/fresh-install-check.sh: a
# package the build needs but this list does not name fails there.
set -euo pipefail

build_pkgs=(
  build-essential cmake ninja-build pkg-config
  libeigen3-dev libcli11-dev nlohmann-json3-dev libfmt-dev libpng-dev
  libhdf5-dev                # recording export (telenano export --hdf5)
  libglfw3-dev libimgui-dev  # the viewer (gui, render) ...
  libopengl-dev libegl-dev libgl-dev   # ... GLVND's libOpenGL and libEGL (FindOpenGL), the GL headers
  libgl1-mesa-dri libegl-mesa0 libglx-mesa0                   # Mesa's software renderer
  libtomlplusplus-dev        # experiment configs (configs/paper.toml)
  libplplot-dev plplot-driver-cairo   # experiment plots (force.png)
  cyclonedds-dev cyclonedds-tools     # master and slave stations over DDS (idlc is in -tools)
  libssl-dev                 # DDS Security: the keystore is made and checked with libcrypto
  libxml2-dev                # ... and its governance and permissions documents read as XML
  pybind11-dev python3-dev python3-numpy   # the Python API (python/, `import telenano`)
)
test_pkgs=(
  libgtest-dev libbenchmark-dev   # the test suites and the benchmark programs
  clang libclang-rt-14-dev   # libFuzzer + sanitizer runtimes for the fuzz targets
  clang-format-14            # the style check (.clang-format)
  gwyddion                   # the optional converter for the formats we do not read natively
  libgwyddion20-dev libglib2.0-dev   # Gwyddion's own blind tip estimate, compared with ours
  xvfb xauth                 # the GUI tests under xvfb-run
  iproute2                   # network-namespace tests (ip, tc netem)
  iptables libnetfilter-queue-dev   # ... the same delay and loss in user space where the kernel has no netem
  debootstrap                # scripts/fresh-install-check.sh
  python3-pytest python3-matplotlib   # the Python API's tests and its examples (matplotlib's Agg backend)
)

pkgs=("${build_pkgs[@]}")
if [[ "${1:-}" == "--tests" ]]; then pkgs+=("${test_pkgs[@]}"); fi

missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "installing: ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
