#!/usr/bin/env bash
# Set up, build and run every test (ctest; GPU tests run on lavapipe/llvmpipe
# with the Vulkan validation layer and KHR_debug checks on).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${POSTFX_BUILD_DIR:-$root/build}
bash "$root/tools/build.sh"
cd "$build"
ctest -j2 --output-on-failure --timeout 600 "$@"
