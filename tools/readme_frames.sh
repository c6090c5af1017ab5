#!/usr/bin/env bash
# Regenerates the demo frames shown in README.md (docs/images/demo_*.png):
# the bundled scene through the default chain on Vulkan and on GL, and the
# renderer's cel shading with depth+normal outlines. Needs a build (tools/build.sh).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${POSTFX_BUILD_DIR:-$root/build}
demo="$build/demo/postfx-demo"
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
common=(--headless --frames 1 --fps 30 --size 640x360)
"$demo" "${common[@]}" --start 1.0 --backend vulkan --preset "$root/demo/presets/default.chain" --out "$tmp/vk" >/dev/null
"$demo" "${common[@]}" --start 2.5 --backend gl --preset "$root/demo/presets/default.chain" --out "$tmp/gl" >/dev/null
"$demo" "${common[@]}" --start 1.5 --backend vulkan --shading cel --effect edges_depth_normal --effect bloom \
  --effect tonemap:curve=aces --out "$tmp/cel" >/dev/null
mkdir -p "$root/docs/images"
cp "$tmp/vk/frame_0000.png" "$root/docs/images/demo_default_vulkan.png"
cp "$tmp/gl/frame_0000.png" "$root/docs/images/demo_default_gl.png"
cp "$tmp/cel/frame_0000.png" "$root/docs/images/demo_cel_outlines.png"
echo "readme_frames: docs/images/demo_{default_vulkan,default_gl,cel_outlines}.png"
