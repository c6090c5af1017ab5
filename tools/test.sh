#!/usr/bin/env bash
# Set up, build and run every test: ctest in the normal build (GPU tests on
# lavapipe/llvmpipe with the Vulkan validation layer and KHR_debug checks on),
# then the unit, CLI and Vulkan tests again under ASan + UBSan + LSan
# (tools/sanitize.sh), then every fuzz target for a bounded time
# (tools/fuzz.sh, POSTFX_FUZZ_SECONDS per target, default 30).
# The unit, CLI and Vulkan tests run in the sanitizer stage only (see below).
# Extra arguments go to the first ctest only (bash tools/test.sh -L vulkan),
# which then runs exactly what they select;
# POSTFX_TEST_STAGES=normal (or sanitize, fuzz, or a comma list) runs only those.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${POSTFX_BUILD_DIR:-$root/build}
stages=",${POSTFX_TEST_STAGES:-normal,sanitize,fuzz},"
bash "$root/tools/build.sh"
start=$SECONDS
if [[ $stages == *,normal,* ]]; then
  # With the sanitizer stage to come and no test selection given, the tests
  # labelled unit, cli or vulkan run there only (under ASan + UBSan + LSan),
  # not twice: the normal build runs the GL, cross-backend, demo, install,
  # vkBasalt, steady-state and benchmark-smoke tests.
  select=("$@")
  if [[ $# -eq 0 && $stages == *,sanitize,* ]]; then select=(-LE '^(unit|cli|vulkan)$'); fi
  ( cd "$build" && ctest -j2 --output-on-failure --timeout 600 "${select[@]}" )
  echo "test.sh: normal build's tests passed ($((SECONDS - start)) s)"
fi
if [[ $stages == *,sanitize,* ]]; then
  start=$SECONDS
  bash "$root/tools/sanitize.sh"
  echo "test.sh: sanitizer build's tests passed ($((SECONDS - start)) s)"
fi
if [[ $stages == *,fuzz,* ]]; then
  start=$SECONDS
  bash "$root/tools/fuzz.sh" "${POSTFX_FUZZ_SECONDS:-30}"
  echo "test.sh: fuzzing found nothing ($((SECONDS - start)) s)"
fi
