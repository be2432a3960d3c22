#!/usr/bin/env bash
# Generates the synthetic stand-in light fields the examples use (`lsfield synth` / `lsfield warp`)
# into OUT/<example>/data/, by default beside the examples. Files that exist are kept, so a second
# run costs nothing. usage: make-data.sh [OUT] [LSFIELD]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
out=${1:-$here}
lsfield=${2:-$here/../build/lsfield-cli/lsfield}
if [ ! -x "$lsfield" ]; then
  echo "make-data.sh: $lsfield not found (build LightShop first)" >&2
  exit 2
fi
# gen FILE ARGS...: `lsfield ARGS... -o FILE` unless FILE exists, never leaving half a file.
source "$here/../scripts/lib/gen-lightfield.sh"
# 16x16 views of 256x256: the size of the refocusing benchmark (docs/performance.md).
gen "$out/refocus/data/cards.lsf" synth refocus --views 16x16 --size 256x256 --samples 2
gen "$out/toy/data/statue.lsf" synth statue --views 9x9 --size 192x192 --samples 2
gen "$out/toy/data/flower.lsf" synth flower --views 9x9 --size 192x192 --samples 2
gen "$out/toy/data/highlight.lsf" synth highlight --views 9x9 --size 192x192 --samples 2
# The glass ball in front of the figures: centre [0, 0.05, -0.45], radius 0.28, index 1.3.
gen "$out/toy/data/glass_ball.lsf" warp sphere --center 0,0.05,-0.45 --radius 0.28 --ior 1.3 --views 8x8 --size 128x128
# Sphere-plane: cameras on a sphere of radius 3 around the figure (centre [0, 0, -1]).
gen "$out/orbit/data/statue_sphere.lsf" synth statue --parameterization sphere-plane --views 24x5 --size 128x128 --samples 2
# The cards at an eye's scale (examples/eye): a centre view where the pupil is, fine pixels.
gen "$out/eye/data/cards-fine.lsf" synth refocus --views 3x3 --size 1024x1024 --samples 2
# Two cards that pass in front of each other as the camera orbits, one light field each.
gen "$out/crossing/data/crossing_a.lsf" synth crossing-a --parameterization sphere-plane --views 24x5 --size 128x128 --samples 2
gen "$out/crossing/data/crossing_b.lsf" synth crossing-b --parameterization sphere-plane --views 24x5 --size 128x128 --samples 2
