#!/usr/bin/env bash
# The main job: install what is needed, build telenano, run the demo.
# With a display ($DISPLAY or $WAYLAND_DISPLAY set): the GUI on the synthetic
# Fig. 5 surface with the virtual device and live forces. Without one: the
# headless demo (the force curve, the simulated AFM, the touch-z and
# deform-sequence experiments), printing where their figures are.
# Usage (as root on Debian 12):  bash scripts/demo.sh [options of `telenano gui` or `telenano demo`]
#   e.g. bash scripts/demo.sh --surface my_scan.gwy
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DTELENANO_BUILD_TESTS=OFF -DTELENANO_BUILD_BENCH=OFF -DCMAKE_UNITY_BUILD=ON -DCMAKE_UNITY_BUILD_BATCH_SIZE=16 >/dev/null
# telenano_python: the Python API in build/python (PYTHONPATH=build/python python3 -c "import telenano").
cmake --build build --target telenano telenano_python
if [[ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" && -z "${TELENANO_HEADLESS:-}" ]]; then
  exec ./build/src/app/telenano gui --device virtual "$@"
fi
exec ./build/src/app/telenano demo "$@"
