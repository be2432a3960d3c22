#!/usr/bin/env bash
# Runs a command under its own Xvfb on a free display (Xvfb -displayfd chooses it, so parallel
# tests never collide), and ends Xvfb when the command ends or when this script is signalled.
# Usage: with_xvfb.sh COMMAND [ARGS...]
set -uo pipefail
command -v Xvfb >/dev/null || { echo "with_xvfb.sh: Xvfb is not installed" >&2; exit 77; }
fifo="$(mktemp -u)"
mkfifo "$fifo"
Xvfb -displayfd 3 -nolisten tcp -screen 0 640x480x24 3>"$fifo" >/dev/null 2>&1 &
xvfb=$!
child=""
cleanup() {
  [ -n "$child" ] && kill "$child" 2>/dev/null
  kill "$xvfb" 2>/dev/null
  wait "$xvfb" 2>/dev/null
  rm -f "$fifo"
}
trap cleanup EXIT
trap 'exit 143' TERM INT HUP
read -r -t 30 display <"$fifo" || { echo "with_xvfb.sh: Xvfb did not start" >&2; exit 1; }
DISPLAY=":$display" "$@" &
child=$!
wait "$child"
