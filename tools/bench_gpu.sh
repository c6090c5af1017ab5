#!/usr/bin/env bash
# Builds postfx_bench and runs the whole benchmark on a machine with a real
# GPU, writing the same tables as docs/generated/benchmarks.md plus absolute
# milliseconds into docs/generated/benchmarks-gpu.md (tools/bench_table.py
# --absolute).
#
#   bash tools/bench_gpu.sh [--size WxH] [--min-time S] [--filter REGEX] [--out FILE] [--cpu-fallback]
#
# The GPU: Vulkan takes the highest-ranked physical device (discrete first;
# POSTFX_BENCH_VULKAN_DEVICE=<name substring> picks one), GL an EGL device
# context (POSTFX_BENCH_GL=egl: the first EGL device that is not Mesa's
# software one; POSTFX_BENCH_EGL_DEVICE=renderD129 picks one). OSMesa, the
# tests' GL context, and EGL's software device are Mesa's llvmpipe: never a
# GPU. A GLX or GLFW window context would need a display; Xvfb's GLX is
# llvmpipe too. So the script refuses a run in which any backend's device
# is llvmpipe/lavapipe/softpipe, unless it runs as the CPU fallback.
#
# CPU fallback (no nvidia-smi, or --cpu-fallback): the same steps on Mesa's
# software devices (Vulkan lavapipe, GL through EGL's software device), at
# 640x360 unless --size is given, every page line saying so, written to
# BUILD/benchmarks-gpu-cpu-fallback.md (never over the GPU page) unless
# --out is given. It exists so the script can be tested without a GPU.
#
# Build: ${POSTFX_GPU_BUILD_DIR:-build-gpu}, Release, benchmarks only (no
# tests, no tools); Debian packages as tools/setup.sh installs them
# (POSTFX_SKIP_SETUP=1 skips that). POSTFX_GPU_REUSE_BUILD=1 builds
# postfx_bench in an existing, already configured build folder instead.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${POSTFX_GPU_BUILD_DIR:-$root/build-gpu}
size="" min_time=0.2 filter="" out="" fallback=0
while [ $# -gt 0 ]; do
  case "$1" in
    --size) size=$2; shift 2 ;;
    --min-time) min_time=$2; shift 2 ;;
    --filter) filter=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --cpu-fallback) fallback=1; shift ;;
    *) echo "bench_gpu.sh: unknown argument '$1'" >&2; exit 2 ;;
  esac
done

gpu_name="" driver=""
if [ "$fallback" = 0 ]; then
  if command -v nvidia-smi >/dev/null 2>&1 && nvidia-smi -L >/dev/null 2>&1; then
    gpu_name=$(nvidia-smi --query-gpu=name --format=csv,noheader | head -1)
    driver=$(nvidia-smi --query-gpu=driver_version --format=csv,noheader | head -1)
  else
    echo "bench_gpu.sh: no NVIDIA GPU (nvidia-smi missing or failing): running the CPU fallback" >&2
    fallback=1
  fi
fi

if [ "${POSTFX_SKIP_SETUP:-0}" != 1 ]; then bash "$root/tools/setup.sh"; fi
if [ "${POSTFX_GPU_REUSE_BUILD:-0}" != 1 ]; then
  launcher=()
  if command -v ccache >/dev/null 2>&1; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
  cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DPOSTFX_BUILD_BENCHMARKS=ON \
    -DPOSTFX_BUILD_TESTS=OFF -DPOSTFX_BUILD_TOOLS=OFF "${launcher[@]}" >/dev/null
fi
cmake --build "$build" --target postfx_bench -j"$(nproc)"

export POSTFX_BENCH_GL=egl
if [ "$fallback" = 1 ]; then
  export POSTFX_BENCH_EGL_DEVICE=software
  size=${size:-640x360}
  out=${out:-$build/benchmarks-gpu-cpu-fallback.md}
  machine="**CPU FALLBACK — NOT A GPU.** No GPU was found (or --cpu-fallback was given), so these are \
Mesa's software rasterisers (Vulkan lavapipe; GL llvmpipe through EGL's software device) on \
$(nproc) CPU cores: the milliseconds are this CPU's and say nothing about a GPU; the run only shows \
that tools/bench_gpu.sh works. On a GPU machine the script writes docs/generated/benchmarks-gpu.md."
else
  size=${size:-1920x1080}
  out=${out:-$root/docs/generated/benchmarks-gpu.md}
  machine="**A real GPU: $gpu_name** (NVIDIA driver $driver), Vulkan on that physical device, GL through \
an EGL device context on it (tools/bench_gpu.sh). Milliseconds are wall-clock per frame including the \
sync probe's 1×1 draw and 4-byte read-back (a full round trip per frame, which a pipelined application \
would not wait for); \`×copy\` and \`×floor\` are measured as on the CPU page."
fi

args=("$build" "$out" --size "$size" --min-time "$min_time" --absolute --machine "$machine")
if [ -n "$filter" ]; then args+=(--filter "$filter"); fi
python3 "$root/tools/bench_table.py" "${args[@]}"

# Every backend's device, as the benchmarks reported it: a software device
# in a GPU run means the run did not measure the GPU.
devices=$(python3 - "$build/bench/benchmarks.json" <<'EOF'
import json, sys
seen = {}
for b in json.load(open(sys.argv[1]))["benchmarks"]:
    seen.setdefault(b["name"].split("/", 1)[0], b.get("label", "").split(" | ")[0])
print("\n".join(f"{k}: {v}" for k, v in seen.items()))
EOF
)
echo "$devices" >&2
if [ "$fallback" = 0 ] && echo "$devices" | grep -qiE "llvmpipe|lavapipe|softpipe|swrast"; then
  echo "bench_gpu.sh: a backend ran on a software device (above): not a GPU run; $out is not valid" >&2
  exit 1
fi
echo "bench_gpu.sh: wrote $out ($([ "$fallback" = 1 ] && echo 'CPU fallback' || echo "$gpu_name"), $size)" >&2
