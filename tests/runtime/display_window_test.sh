#!/usr/bin/env bash
# lsrender --display --watch (docs/quilts.md, "On the display"): the panel fullscreen on monitor 0
# of an Xvfb screen the calibration's size, grabbed from the X server and compared with the
# headless panel render of the same scene (within 1/255); Ctrl-C ends it with status 0; a monitor
# that is not there is refused (R0001).
# usage: display_window_test.sh LSRENDER DATA_DIR   (DATA_DIR: tests/data/display)
set -u
lsrender=$1
data=$2
for tool in xvfb-run ffmpeg python3; do
  command -v "$tool" >/dev/null || { echo "SKIP: $tool is not installed (scripts/install-deps.sh installs it)"; exit 77; }
done
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export MESA_SHADER_CACHE_DISABLE=true
args=("$data/scene.toml" "$data/spheres.lsl" --display "$data/visual.json")
"$lsrender" "${args[@]}" -q -o "$work/panel.png" || { echo "FAIL: the headless panel"; exit 1; }

inner='
set -u
lsrender=$1; work=$2; shift 2
"$lsrender" "$@" --watch --monitor 0 2>"$work/err" &
pid=$!
trap "kill -9 $pid 2>/dev/null" EXIT
same=no
# Until the window shows the panel (a bound that only ends a hang, not a time asserted).
for i in $(seq 300); do
  kill -0 $pid 2>/dev/null || break
  if ffmpeg -v error -f x11grab -draw_mouse 0 -video_size 64x48 -i "$DISPLAY" -frames:v 1 -y "$work/grab.png" 2>/dev/null &&
     python3 - "$work/grab.png" "$work/panel.png" <<PY
import subprocess, sys
def rgb(f):
    return subprocess.run(["ffmpeg", "-v", "error", "-i", f, "-f", "rawvideo", "-pix_fmt", "rgb24", "-"],
                          capture_output=True, check=True).stdout
a, b = rgb(sys.argv[1]), rgb(sys.argv[2])
sys.exit(0 if len(a) == len(b) == 64 * 48 * 3 and max(abs(x - y) for x, y in zip(a, b)) <= 1 else 1)
PY
  then same=yes; break; fi
  sleep 0.2
done
kill -INT $pid
wait $pid
status=$?
cat "$work/err"
[ "$same" = yes ] || { echo "FAIL: the window never showed the headless panel"; exit 1; }
[ $status -eq 0 ] || { echo "FAIL: lsrender ended with status $status after Ctrl-C"; exit 1; }
grep -q "showed [0-9]* frame" "$work/err" || { echo "FAIL: no closing line"; exit 1; }
"$lsrender" "$@" --watch --monitor 3 2>"$work/err3"
status=$?
cat "$work/err3"
[ $status -eq 1 ] && grep -q "error\[R0001\]: window: no monitor 3 (there is 1, from 0)" "$work/err3" ||
  { echo "FAIL: monitor 3 was not refused"; exit 1; }
'
xvfb-run -a -s "-screen 0 64x48x24" bash -c "$inner" _ "$lsrender" "$work" "${args[@]}" || exit 1
echo "1 passed, 0 failed"
