#!/usr/bin/env bash
# The main job: set up, build, render the bundled glTF scene headless on both
# backends through the default chain (demo/presets/default.chain: velocity
# motion blur, depth of field, bloom, ACES tone mapping; the renderer draws
# only the buffers that chain reads), then run the image effects on the
# project's default image with the CLI. Results: build/demo/.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${POSTFX_BUILD_DIR:-$root/build}
bash "$root/tools/build.sh"
out="$build/demo"
mkdir -p "$out"
for backend in vulkan gl; do
  "$build/demo/postfx-demo" --headless --backend $backend --frames 8 --fps 10 --size 640x360 \
    --preset "$root/demo/presets/default.chain" --out "$out/scene_$backend"
done
same=0; total=0
for f in "$out"/scene_vulkan/frame_*.png; do
  total=$((total + 1)); cmp -s "$f" "$out/scene_gl/$(basename "$f")" && same=$((same + 1))
done
echo "demo: scene frames in $out/scene_{vulkan,gl}/ (contact sheets: contact_sheet.png; $same of $total frames byte-identical between backends)"
"$build/demo/postfx-default-image" "$out/default.png"
postfx="$build/cli/postfx"
for backend in vulkan gl; do
  "$postfx" apply --backend $backend --effect sepia "$out/default.png" "$out/sepia_yiq_$backend.png"
  "$postfx" apply --backend $backend --effect sepia:method=lut "$out/default.png" "$out/sepia_lut_$backend.png"
  "$postfx" apply --backend $backend --effect monochrome "$out/default.png" "$out/monochrome_$backend.png"
  "$postfx" apply --backend $backend --effect sepia --effect monochrome:weights=rec601:tint_light=0.2,1,0.2 \
    "$out/default.png" "$out/sepia_green_$backend.png"
  "$postfx" apply --backend $backend --effect canny:max_iterations=512 "$out/default.png" "$out/canny_$backend.png"
  "$postfx" apply --backend $backend --effect cartoon "$out/default.png" "$out/cartoon_$backend.png"
  "$postfx" apply --backend $backend --effect bloom:threshold=0.8:intensity=0.4 --effect tonemap:curve=aces \
    "$out/default.png" "$out/bloom_tonemap_$backend.png"
done
for name in sepia_yiq sepia_lut monochrome sepia_green canny cartoon bloom_tonemap; do
  if cmp -s "$out/${name}_vulkan.png" "$out/${name}_gl.png"; then same="identical"; else same="DIFFERENT"; fi
  echo "demo: $out/${name}_{vulkan,gl}.png ($same on both backends)"
done
