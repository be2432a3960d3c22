#!/usr/bin/env bash
# Installs what is missing, builds, and runs the main job on the built-in examples: renders every
# example scene with lsrender into out/ (out/refocus.png first), after generating the synthetic
# stand-in light fields they use. The real-data examples render when ../shared/data is present.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/build.sh
export MESA_SHADER_CACHE_DISABLE=true
mkdir -p out
examples/make-data.sh examples build/lsfield-cli/lsfield
status=0
render() {  # render EXAMPLE SHADER [lsrender options...]
  local dir=examples/$1 shader=$2
  shift 2
  local name
  name=$(basename "$shader" .lsl)
  local out="out/$name.png"
  [ "$(basename "$dir")" != "$name" ] && out="out/$(basename "$dir").png"
  if ./build/lsrender-cli/lsrender "$dir/scene.toml" "$dir/$shader" -o "$out" "$@"; then
    echo "rendered $dir/$shader -> $out"
  else
    status=1
  fi
}
render refocus refocus.lsl
render refocus-progressive refocus-progressive.lsl
render multifocal multifocal.lsl
render toy toy.lsl
render relight relight.lsl
render warp warp.lsl --time 0.5
render orbit orbit.lsl --time 0.6
render crossing crossing.lsl --camera back
render all-in-focus all-in-focus.lsl
render eye eye.lsl
# The focus pull (docs/animation.md): 25 frames over its two seconds, out/pull/00.png to 24.png.
if ./build/lsrender-cli/lsrender examples/refocus/pull.toml examples/refocus/refocus.lsl --size 256x256 \
    --frames 0-24 --fps 12 --overwrite -q -o 'out/pull/%02d.png'; then
  echo "rendered examples/refocus/pull.toml -> out/pull/00.png ... 24.png"
else
  status=1
fi
if [ -d ../shared/data/hci-antinous-9x9-512 ]; then
  render hci-refocus refocus.lsl --camera near
else
  echo "skipped examples/hci-refocus: ../shared/data/hci-antinous-9x9-512 is absent"
fi
if [ -d ../shared/data/stanford-lego-knights-17x17-256 ]; then
  render stanford-refocus refocus.lsl --size 256x256
else
  echo "skipped examples/stanford-refocus: ../shared/data/stanford-lego-knights-17x17-256 is absent"
fi
exit $status
