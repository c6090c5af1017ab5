#!/usr/bin/env bash
# Builds gl_consumer.cpp the way a project without CMake would, with the
# compile and link flags pkg-config gives for the installed postfx-gl (and
# OSMesa for the host's own context), then runs it.
#   build_and_run.sh <c++ compiler> <pkg-config dir of the prefix> <work dir>
set -euo pipefail
cxx=$1
export PKG_CONFIG_PATH=$2
work=$3
here=$(cd "$(dirname "$0")" && pwd)
mkdir -p "$work"
flags=$(pkg-config --cflags --libs postfx-gl osmesa)
libdir=$(pkg-config --variable=libdir postfx-gl)
echo "pkg-config --cflags --libs postfx-gl osmesa: $flags"
# The prefix is not on the loader's path: the program carries it (rpath).
# shellcheck disable=SC2086  # the flags are words
"$cxx" -std=c++20 -Wall -Wextra -o "$work/gl_consumer" "$here/gl_consumer.cpp" $flags -Wl,-rpath,"$libdir"
"$work/gl_consumer"
