#!/usr/bin/env bash
# Builds the libFuzzer targets (fuzz/) with clang in a build folder of their
# own and runs each for a bounded time; fails on any crash, sanitizer report,
# timeout or out-of-memory. A crashing input is left in $build/findings/<target>/;
# once fixed, commit it under fuzz/regressions/<target>/ (the normal unit tests
# replay that folder).
#   tools/fuzz.sh [SECONDS_PER_TARGET]     (default 20; env POSTFX_FUZZ_BUILD_DIR)
# The README's test command (tools/test.sh) runs it with 30 s per target.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${POSTFX_FUZZ_BUILD_DIR:-$root/build-fuzz}
seconds=${1:-20}
cxx=$(command -v clang++-14 || command -v clang++ || true)
if [ -z "$cxx" ]; then echo "fuzz.sh: no clang++ found (libFuzzer needs clang)" >&2; exit 1; fi
launcher=()
if command -v ccache >/dev/null; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER="$cxx" "${launcher[@]}" \
  -DPOSTFX_BUILD_FUZZERS=ON -DPOSTFX_BUILD_TESTS=OFF -DPOSTFX_BUILD_TOOLS=OFF -DPOSTFX_BUILD_GL=OFF \
  -DPOSTFX_BUILD_VULKAN=OFF >/dev/null
targets=(image cli_args gltf effect cube)
ninja -C "$build" -j"${POSTFX_FUZZ_JOBS:-2}" "${targets[@]/#/fuzz_}" fuzz_make_seeds fuzz_scene_gen

# Seed corpora: generated images, argument lists and LUT files, the demo's
# scene, every effect file in the repository, every committed regression
# input. libFuzzer adds what it finds to a copy.
seeds=$build/seeds
rm -rf "$seeds" && mkdir -p "$seeds/gltf" "$seeds/effect"
"$build/fuzz/fuzz_make_seeds" "$seeds"
( cd "$seeds/gltf" && "$build/fuzz/fuzz_scene_gen" . >/dev/null )
for f in "$root"/shaders_src/effects/*.pfx "$root"/tests/effects/*.pfx; do cp "$f" "$seeds/effect/"; done
for t in "${targets[@]}"; do
  if [ -d "$root/fuzz/regressions/$t" ]; then
    find "$root/fuzz/regressions/$t" -type f ! -name README.md -exec cp {} "$seeds/$t/" \;
  fi
done

status=0
for t in "${targets[@]}"; do
  work=$build/run/$t
  rm -rf "$work" && mkdir -p "$work/corpus" "$build/findings/$t"
  cp "$seeds/$t"/* "$work/corpus/"
  # The glTF entry writes its input into the current folder, next to the seed's .bin.
  cp "$seeds/gltf"/*.bin "$work/" 2>/dev/null || true
  log=$build/run/$t.log
  if ( cd "$work" && ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=1 UBSAN_OPTIONS=print_stacktrace=1 \
       "$build/fuzz/fuzz_$t" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
       -artifact_prefix="$build/findings/$t/" corpus >"$log" 2>&1 ); then
    execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo "?")
    echo "fuzz.sh: $t: $execs executions in ${seconds} s, no crash"
  else
    echo "fuzz.sh: $t: FAILED (log $log, input in $build/findings/$t/)" >&2
    grep -m5 -E 'ERROR|SUMMARY|runtime error' "$log" >&2 || tail -20 "$log" >&2
    status=1
  fi
done
exit $status
