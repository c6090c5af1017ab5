#!/usr/bin/env bash
# Builds the unit, CLI and Vulkan tests with AddressSanitizer + UBSan (+ LSan)
# in a build folder of their own and runs them; fails on any finding in
# postfx's code. Leak reports from the Mesa driver are suppressed, each for a
# stated reason (tools/sanitizers/lsan.supp). Part of the README's test command.
#   tools/sanitize.sh [extra ctest arguments]   (env POSTFX_SANITIZE_BUILD_DIR)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${POSTFX_SANITIZE_BUILD_DIR:-$root/build-sanitize}
launcher=()
if command -v ccache >/dev/null; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
# -O1 -g1: what ASan recommends (frames intact, line numbers in reports) and
# faster to compile than the normal build's -O2 -g.
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1" \
  "${launcher[@]}" -DPOSTFX_SANITIZE=ON -DPOSTFX_BUILD_BENCHMARKS=OFF >/dev/null
ninja -C "$build" -j"${POSTFX_SANITIZE_JOBS:-2}" postfx_unit_tests postfx_support_tests postfx_gpu_tests \
  postfx_cli_tests postfx postfx_fault_tests postfx_determinism_tests postfx_demo_scene_tests postfx_demo_anim_tests \
  postfx_demo_scene_gen_tests

# The evidence for the one suppression: OSMesa leaks with no postfx code at all.
probe=$build/osmesa_leak_probe
c++ -std=c++20 -fsanitize=address -g1 "$root/tests/sanitize/osmesa_leak_probe.cpp" -lOSMesa -o "$probe"
echo "sanitize.sh: OSMesa alone: $(LSAN_OPTIONS= "$probe" 2>&1 | grep -E '^SUMMARY|probe:' | tr '\n' ' ')"

# The Vulkan loader dlcloses the driver before the process ends; LSan then
# cannot name the frames of anything the driver leaked, and a suppression by
# library cannot match. Preloading the driver (after the ASan runtime, which
# must come first) keeps it mapped until the leak check.
preload="$(gcc -print-file-name=libasan.so)"
for lib in /usr/lib/x86_64-linux-gnu/libvulkan_lvp.so; do
  if [ -e "$lib" ]; then preload="$preload:$lib"; fi
done
export LD_PRELOAD="$preload"
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=0:halt_on_error=1:detect_stack_use_after_return=0:strict_string_checks=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
export LSAN_OPTIONS="suppressions=$root/tools/sanitizers/lsan.supp:print_suppressions=1"
cd "$build"
# unit: core, effect files, images, CLI parsing; cli: the tool as a process;
# vulkan: every GPU test on lavapipe with the validation layer, faults and
# determinism included (those two also run GL through OSMesa). The GL-only
# tests run in the normal build only (llvmpipe through OSMesa is slow under
# ASan's allocator).
ctest -j2 --output-on-failure --timeout 900 -L '^(unit|cli|vulkan)$' -E 'NOT_BUILT|core_isolation|core_public_headers|^install\.' "$@"
