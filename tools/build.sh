#!/usr/bin/env bash
# Installs missing Debian packages, configures and builds postfx into
# ${POSTFX_BUILD_DIR:-build}. Idempotent; extra arguments go to cmake.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${POSTFX_BUILD_DIR:-$root/build}
bash "$root/tools/setup.sh"
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DPOSTFX_BUILD_BENCHMARKS=ON "$@" >/dev/null
cmake --build "$build" -j2
