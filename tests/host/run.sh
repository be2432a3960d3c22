#!/usr/bin/env bash
# The host-program example under a private X server: renders its fixed test layout and checks the
# occlusion both ways from the pixels (check_occlusion.py), and the cube pushed half into the cards
# with per-pixel depth against the analytic intersection (check_pushed.py).
#   tests/host/run.sh HOST LSFIELD
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
host=$1
lsfield=$2
work=$(mktemp -d)
xvfb_pid=""
cleanup() {
  if [ -n "$xvfb_pid" ]; then
    kill "$xvfb_pid" 2>/dev/null || true
    wait "$xvfb_pid" 2>/dev/null || true
  fi
  rm -rf "$work"
}
trap cleanup EXIT
"$lsfield" synth statue --views 9x9 --size 96x96 --samples 1 -o "$work/statue.lsf" > /dev/null
"$lsfield" synth flower --views 9x9 --size 96x96 --samples 1 -o "$work/flower.lsf" > /dev/null
"$lsfield" synth refocus --views 9x9 --size 128x128 --samples 1 -o "$work/cards.lsf" > /dev/null
# A free display: Xvfb picks the number and writes it to the pipe.
mkfifo "$work/display"
Xvfb -displayfd 3 -screen 0 800x600x24 -nolisten tcp 3> "$work/display" 2> "$work/xvfb.log" &
xvfb_pid=$!
read -r -t 30 display < "$work/display" || { echo "Xvfb did not start:"; cat "$work/xvfb.log"; exit 1; }
DISPLAY=":$display" MESA_SHADER_CACHE_DISABLE=true "$host" "$work/statue.lsf" "$work/flower.lsf" "$work/cards.lsf" --size 320x200 \
  --probe "$work/probe"
python3 "$here/check_occlusion.py" "$work/probe"
python3 "$here/check_pushed.py" "$work/probe"
