#!/usr/bin/env bash
# Runs postfx-demo in windowed mode for a few frames under a private Xvfb
# (started and stopped here; Xvfb picks a free display itself through
# -displayfd, so parallel tests never collide), with validation on: any
# Vulkan validation / KHR_debug message, a failed window or swapchain, or a
# non-zero exit fails the test.
#   run_windowed.sh POSTFX_DEMO BACKEND [extra demo arguments...]
set -euo pipefail
demo=$1; backend=$2; shift 2
command -v Xvfb >/dev/null || { echo "Xvfb is not installed (tools/setup.sh installs it)"; exit 1; }
fifo=$(mktemp -u); mkfifo "$fifo"
Xvfb -displayfd 3 -screen 0 640x480x24 -nolisten tcp 3>"$fifo" 2>/dev/null &
xpid=$!
trap 'kill $xpid 2>/dev/null || true; wait $xpid 2>/dev/null || true; rm -f "$fifo"' EXIT
read -r -t 20 display <"$fifo" || { echo "Xvfb did not start"; exit 1; }
echo "Xvfb on :$display (pid $xpid)"
DISPLAY=:$display "$demo" --backend "$backend" --frames 6 --size 160x96 --validation "$@"
