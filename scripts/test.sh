#!/usr/bin/env bash
# Installs what is missing, builds, and runs the whole test suite.
# scripts/test-sanitizers.sh (the hostile-input parts under ASan and UBSan, build-asan/) and
# scripts/test-compiler-only.sh (-DLIGHTSHOP_WITH_RUNTIME=OFF, build-compiler-only/) run beside it.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/build.sh
# Light fields imported on the fly are cached (docs/lightfield-format.md, "The import cache"):
# the suite's entries go under build/, not into the user's ~/.cache.
export LIGHTSHOP_CACHE_DIR="${LIGHTSHOP_CACHE_DIR:-$PWD/build/import-cache}"
ctest --test-dir build --output-on-failure --parallel "$(nproc)" --timeout 600
