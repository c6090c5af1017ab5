#!/usr/bin/env bash
# Renders the demo's bundled scene through postfx and through vkBasalt's layer
# (lut, cas, fxaa, deband, smaa) under a private Xvfb on lavapipe, and writes
# docs/generated/vs-vkbasalt.md with docs/generated/vs-vkbasalt/*.png
# (docs/vs-vkbasalt.md explains it). About a minute; needs a built tree.
# Usage: tools/vs_vkbasalt.sh [BUILD_DIR] [--frames N]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=$root/build
if [ $# -gt 0 ] && [ "${1#--}" = "$1" ]; then build=$1; shift; fi
ninja -C "$build" postfx-demo postfx postfx_vs_vkbasalt
"$root/tests/vkbasalt/run_vs_vkbasalt.sh" "$build/demo/postfx-demo" "$build/tests/postfx_vs_vkbasalt" \
  "$build/cli/postfx" "$build/vs_vkbasalt" --doc "$root/docs/generated/vs-vkbasalt.md" \
  "$root/docs/generated/vs-vkbasalt" "$@"
