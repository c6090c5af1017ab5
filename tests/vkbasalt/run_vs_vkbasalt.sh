#!/usr/bin/env bash
# The side-by-side comparison of postfx with vkBasalt (docs/vs-vkbasalt.md):
# the demo's bundled scene, windowed Vulkan on lavapipe under a private Xvfb
# whose screen is the window (640x360), a still scene and camera so that
# every frame is the same. Runs: the untouched frame (no effect), then per
# effect the postfx chain with it and vkBasalt's layer with it (no postfx
# effect; ENABLE_VKBASALT=1, a generated vkBasalt.conf with the matched
# parameters). vkBasalt works inside vkQueuePresentKHR, so each run is
# captured from the X server: Xvfb -fbdir keeps its screen as an XWD file,
# read while the demo holds its last frame (--hold-file); two reads 0.2 s
# apart must be identical. Frame times: the demo's per-frame times
# (--frame-times), median of the frames after the first 10.
#
#   run_vs_vkbasalt.sh DEMO TOOL CLI WORKDIR [--frames N] [--doc FILE.md IMAGEDIR] [--check]
# --doc writes the report and its images; --check fails (exit 1) where an
# effect expected to match differs beyond the bounds stated below, or where
# vkBasalt differs from the model of its published variant beyond them.
set -euo pipefail
demo=$1 tool=$2 cli=$3 work=$4; shift 4
frames=60 doc= images= check=0
while [ $# -gt 0 ]; do
  case $1 in
    --frames) frames=$2; shift 2 ;;
    --doc) doc=$2 images=$3; shift 3 ;;
    --check) check=1; shift ;;
    *) echo "run_vs_vkbasalt.sh: unknown argument '$1'"; exit 2 ;;
  esac
done
W=640 H=360 warmup=10
total=$((frames + warmup))
layer_json=/usr/share/vulkan/implicit_layer.d/vkBasalt.json
command -v Xvfb >/dev/null || { echo "Xvfb is not installed (tools/setup.sh installs it)"; exit 1; }
[ -e "$layer_json" ] || { echo "vkBasalt is not installed ($layer_json; tools/setup.sh installs it)"; exit 1; }

rm -rf "$work"; mkdir -p "$work/fb"
fifo=$(mktemp -u); mkfifo "$fifo"
Xvfb -displayfd 3 -screen 0 ${W}x${H}x24 -nolisten tcp -fbdir "$work/fb" 3>"$fifo" 2>"$work/xvfb.log" &
xpid=$!
trap 'kill $xpid 2>/dev/null || true; wait $xpid 2>/dev/null || true; rm -f "$fifo"' EXIT
read -r -t 20 display <"$fifo" || { echo "Xvfb did not start"; exit 1; }
export DISPLAY=:$display MESA_SHADER_CACHE_DISABLE=true
"$tool" cube "$work/test.cube"
vkbasalt_version=$(dpkg-query -W -f='${Version}' vkbasalt 2>/dev/null || echo unknown)

# run NAME vkbasalt|postfx [demo --effect args...]: capture to $work/NAME.png, time to $work/NAME.ms
run() {
  local name=$1 via=$2; shift 2
  local hold=$work/$name.hold env=(DISABLE_VKBASALT=1)
  [ "$via" = vkbasalt ] && env=(ENABLE_VKBASALT=1 VKBASALT_CONFIG_FILE="$work/$name.conf")
  rm -f "$hold"
  env "${env[@]}" "$demo" --backend vulkan --size ${W}x${H} --frames $total --still-scene --still-camera \
      --frame-times --hold-file "$hold" "$@" >"$work/$name.log" 2>&1 &
  local pid=$! i
  for i in $(seq 600); do [ -e "$hold" ] || ! kill -0 $pid 2>/dev/null && break; sleep 0.1; done
  if [ ! -e "$hold" ]; then
    wait $pid || true; echo "$name: the demo ended without holding a frame:"; tail -5 "$work/$name.log"; return 1
  fi
  sleep 0.3; cp "$work/fb/Xvfb_screen0" "$work/$name.a.xwd"
  sleep 0.2; cp "$work/fb/Xvfb_screen0" "$work/$name.b.xwd"
  rm -f "$hold"; wait $pid || { echo "$name: the demo failed:"; tail -5 "$work/$name.log"; return 1; }
  cmp -s "$work/$name.a.xwd" "$work/$name.b.xwd" || { echo "$name: the screen changed during the capture"; return 1; }
  "$tool" xwd "$work/$name.a.xwd" "$work/$name.png"; rm -f "$work/$name".?.xwd
  if [ "$via" = vkbasalt ] && ! grep -q "effects = " "$work/$name.log"; then
    echo "$name: vkBasalt's layer did not load (no 'effects =' in its log)"; return 1
  fi
  # median, mean and minimum of the frame times after the warm-up
  grep -o 'frame [0-9]* [0-9.]* ms' "$work/$name.log" | awk -v w=$warmup '$2 >= w {print $3}' | sort -g |
    awk '{v[NR]=$1; s+=$1} END {if (NR == 0) exit 1; m = NR % 2 ? v[(NR+1)/2] : (v[NR/2] + v[NR/2+1]) / 2;
         printf "%.2f %.2f %.2f\n", m, s / NR, v[1]}' >"$work/$name.ms"
}

postfx_list=$("$cli" list)
postfx_has() { grep -q "^$1 " <<<"$postfx_list"; }
cmp_png() { "$tool" compare "$1" "$2"; }  # "PSNR MAX OVER2" (OVER2: % of values more than 2 codes apart)

effects="lut cas fxaa deband smaa"
run untouched postfx
base=$(cut -d' ' -f1 "$work/untouched.ms")
: >"$work/results.tsv"
failures=()
for e in $effects; do
  "$tool" conf $e "$work/test.cube" "$work/vkbasalt_$e.conf"
  run vkbasalt_$e vkbasalt
  vk_ms=$(cut -d' ' -f1 "$work/vkbasalt_$e.ms")
  vk_changed=$(cmp_png "$work/vkbasalt_$e.png" "$work/untouched.png" | awk '{print $2}')
  [ "$vk_changed" != 0 ] || failures+=("$e: vkBasalt's frame equals the untouched frame (effect not applied?)")
  vk_model=- vk_ref=- px=- px_ms=- px_vk=- px_ref=- px_model=-
  if "$tool" reference vkbasalt $e "$work/untouched.png" "$work/model_$e.png"; then
    vk_model=$(cmp_png "$work/vkbasalt_$e.png" "$work/model_$e.png")
  fi
  has_ref=0
  if "$tool" reference postfx $e "$work/untouched.png" "$work/ref_$e.png"; then
    has_ref=1; vk_ref=$(cmp_png "$work/vkbasalt_$e.png" "$work/ref_$e.png")
  fi
  if postfx_has $e; then
    px=yes
    run postfx_$e postfx --effect "$("$tool" spec $e "$work/test.cube")"
    px_ms=$(cut -d' ' -f1 "$work/postfx_$e.ms")
    px_vk=$(cmp_png "$work/postfx_$e.png" "$work/vkbasalt_$e.png")
    [ $has_ref = 1 ] && px_ref=$(cmp_png "$work/postfx_$e.png" "$work/ref_$e.png")
    [ -e "$work/model_$e.png" ] && px_model=$(cmp_png "$work/postfx_$e.png" "$work/model_$e.png")
  fi
  printf '%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\n' "$e" "$px" "$px_vk" "$px_ref" "$vk_ref" "$vk_model" "$px_model" \
    "$px_ms" "$vk_ms" >>"$work/results.tsv"
  echo "$e: postfx-vs-vkBasalt [$px_vk] postfx-vs-ref [$px_ref] vkBasalt-vs-ref [$vk_ref] vkBasalt-vs-model [$vk_model]" \
       "ms: untouched $base postfx $px_ms vkBasalt $vk_ms"
done
run untouched_end postfx  # the untouched frame again: how far the machine's load moved the times
cat "$work/results.tsv"

if [ -n "$doc" ]; then
  "$(dirname "$0")/write_vs_vkbasalt_doc.sh" "$tool" "$work" "$doc" "$images" "$frames" "$vkbasalt_version"
fi

if [ $check = 1 ]; then
  # Bounds, in 8-bit codes over R, G, B of every pixel (compare's MAX and
  # OVER2, the share of values more than 2 codes apart):
  #  lut (postfx vs vkBasalt): MAX <= 3. Both apply the same table to the
  #   sRGB-encoded colour with trilinear interpolation; postfx reads the fp16
  #   linear frame and encodes it exactly, vkBasalt the 8-bit frame (half a
  #   code apart at most), the table's slopes reach ~1.3, each side rounds
  #   its output (half a code each), and vkBasalt filters its table texture
  #   in hardware: 0.65 + 0.5 + 0.5 + the filter's own rounding.
  #  cas (vkBasalt vs the model of its variant): MAX <= 2: one rounding of
  #   the output on each side plus fp32 arithmetic.
  #  fxaa (vkBasalt vs the model of its variant): OVER2 <= 0.5 %. FXAA
  #   decides hard (early exit, orientation, end of edge), and where a
  #   decision ties fp32 and double may go different ways, moving a pixel
  #   to another blend (many codes); the other pixels agree within 2.
  while IFS=$'\t' read -r e px px_vk px_ref vk_ref vk_model px_model px_ms vk_ms; do
    expect=$("$tool" expect $e)
    if [ "$e" = lut ] && [ "$px" = yes ]; then
      read -r _ max _ <<<"$px_vk"; [ "$max" -le 3 ] || failures+=("lut: postfx and vkBasalt differ by $max codes (bound 3)")
    elif [ "$expect" = yes ] && [ "$px" = yes ]; then
      read -r _ max _ <<<"$px_vk"; [ "$max" -le 3 ] || failures+=("$e: postfx and vkBasalt differ by $max codes (bound 3)")
    fi
    if [ "$e" = cas ]; then
      read -r _ max _ <<<"$vk_model"; [ "$max" -le 2 ] || failures+=("cas: vkBasalt differs from the model of its variant by $max codes (bound 2)")
    fi
    if [ "$e" = fxaa ]; then
      read -r _ _ over <<<"$vk_model"
      awk -v o="$over" 'BEGIN {exit !(o <= 0.5)}' || failures+=("fxaa: $over % of vkBasalt's values are more than 2 codes from the model of its variant (bound 0.5 %)")
    fi
  done <"$work/results.tsv"
fi
if [ ${#failures[@]} -gt 0 ]; then printf 'FAIL: %s\n' "${failures[@]}"; exit 1; fi
echo "run_vs_vkbasalt: done ($work)"
