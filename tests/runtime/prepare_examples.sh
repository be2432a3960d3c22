#!/usr/bin/env bash
# Test fixture: copies the synthetic examples (scene files and programs) into OUT and generates
# their data there with LSFIELD, so tests never write into the source tree.
# usage: prepare_examples.sh SOURCE_EXAMPLES OUT LSFIELD
set -euo pipefail
src=$1
out=$2
lsfield=$3
for dir in "$src"/*/; do
  # Scene folders only (examples/python and examples/host are programs, not scenes).
  [ -e "$dir/scene.toml" ] || continue
  name=$(basename "$dir")
  mkdir -p "$out/$name"
  cp "$dir"/*.toml "$dir"/*.lsl "$out/$name/"
done
"$src/make-data.sh" "$out" "$lsfield" >/dev/null
