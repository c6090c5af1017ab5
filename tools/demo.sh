#!/usr/bin/env bash
# The main job: set up, build, generate the default image, and run sepia (both
# methods), monochrome, Canny, cartoon and a blur + bloom + tone-mapping chain
# on it with both backends. Results: build/demo/.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${POSTFX_BUILD_DIR:-$root/build}
bash "$root/tools/build.sh"
out="$build/demo"
mkdir -p "$out"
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
