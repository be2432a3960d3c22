#!/usr/bin/env bash
# Copies the live window's pictures that the window tests saved (build/tests/live/shots/) into
# docs/images/ for docs/live.md and the README. Run the tests first:
#   ctest --test-dir build -R 'live\.window' && ./scripts/live-screenshots.sh
set -euo pipefail
cd "$(dirname "$0")/.."
shots=build/tests/live/shots
for name in live-toy.png live-window.png live-error.png live-trace.png live-refine-early.png live-refine-done.png; do
  if [[ ! -f "$shots/$name" ]]; then
    echo "live-screenshots: $shots/$name is missing: run ctest -R 'live\\.window' first" >&2
    exit 1
  fi
  cp "$shots/$name" docs/images/"$name"
done
echo "live-screenshots: copied into docs/images/"
