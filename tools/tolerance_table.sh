#!/usr/bin/env bash
# Regenerates docs/testing.md's tolerance table from tests/support/tolerances.cpp
# (the constants the tests assert). Usage: bash tools/tolerance_table.sh [BUILD_DIR]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$root/build}"
[ -f "$build/build.ninja" ] || cmake -S "$root" -B "$build" -G Ninja
cmake --build "$build" --target postfx_tolerance_table
"$build/tests/postfx_tolerance_table" --write "$root/docs/testing.md"
