#!/usr/bin/env bash
# The whole suite once more with two CPU-bound processes beside it, as on a busy machine: no
# test's verdict may depend on timing (tests/README.md). Run after scripts/test.sh (it uses its
# build). The busy loops end with the script, whatever ends it.
#   scripts/test-under-load.sh            the whole suite
#   scripts/test-under-load.sh -R REGEX   some tests (any ctest option)
set -euo pipefail
cd "$(dirname "$0")/.."
busy=()
stop_busy() {
  for pid in "${busy[@]}"; do kill "$pid" 2>/dev/null || true; done
  for pid in "${busy[@]}"; do wait "$pid" 2>/dev/null || true; done
}
trap stop_busy EXIT
trap 'exit 130' INT TERM
for _ in 1 2; do
  bash -c 'while :; do :; done' &
  busy+=("$!")
done
export LIGHTSHOP_CACHE_DIR="${LIGHTSHOP_CACHE_DIR:-$PWD/build/import-cache}"
ctest --test-dir build --output-on-failure --parallel "$(nproc)" --timeout 900 "$@"
