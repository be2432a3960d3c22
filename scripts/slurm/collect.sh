#!/usr/bin/env bash
# Checks that every frame of a sequence rendered by a job array is on disk and, where ffmpeg is
# installed, makes a movie of them (docs/farm.md).
#
#   scripts/slurm/collect.sh 'OUT/%04d.png' A-B [--fps F] [-o movie.mp4]
#
# Exit status: 0 all frames present (and the movie made when asked for and possible), 1 frames
# missing (they are listed; resubmit the array: frames on disk are skipped), 2 usage.
set -euo pipefail
usage() {
  echo "usage: $0 'OUT/%04d.png' A-B [--fps F] [-o movie.mp4]" >&2
  exit 2
}
[ $# -ge 2 ] || usage
pattern=$1 range=$2
shift 2
fps=24 movie=""
while [ $# -gt 0 ]; do
  case "$1" in
    --fps) [ $# -ge 2 ] || usage; fps=$2; shift 2 ;;
    -o) [ $# -ge 2 ] || usage; movie=$2; shift 2 ;;
    *) usage ;;
  esac
done
[[ "$range" =~ ^([0-9]+)-([0-9]+)$ ]] || usage
first=$((10#${BASH_REMATCH[1]})) last=$((10#${BASH_REMATCH[2]}))
[ "$first" -le "$last" ] || usage
[[ "$pattern" =~ %0?[0-9]*d ]] || { echo "$0: the pattern needs a %04d (or %d) where the frame number goes" >&2; exit 2; }
[[ "$fps" =~ ^[0-9]+([.][0-9]+)?$ ]] || usage

missing=()
for ((frame = first; frame <= last; frame++)); do
  # shellcheck disable=SC2059 # the pattern is the frame pattern lsrender was given
  file=$(printf "$pattern" "$frame")
  [ -f "$file" ] || missing+=("$frame")
done
total=$((last - first + 1))
if [ ${#missing[@]} -gt 0 ]; then
  echo "collect: ${#missing[@]} of $total frames missing: ${missing[*]}" >&2
  echo "collect: resubmit the array (or the failed tasks); frames on disk are skipped" >&2
  exit 1
fi
echo "collect: all $total frames present ($first-$last)"
[ -n "$movie" ] || exit 0
if ! command -v ffmpeg >/dev/null 2>&1; then
  echo "collect: ffmpeg is not installed: no movie made; the frames are $pattern" >&2
  exit 0
fi
# Frames composited over black (premultiplied), padded to even sides, H.264 in the pixel format
# every player reads.
ffmpeg -loglevel error -y -framerate "$fps" -start_number "$first" -i "$pattern" -frames:v "$total" \
  -vf "premultiply=inplace=1,pad=ceil(iw/2)*2:ceil(ih/2)*2,format=yuv420p" -c:v libx264 "$movie"
echo "collect: wrote $movie"
