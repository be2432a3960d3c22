#!/usr/bin/env bash
# Installs what is missing, builds, and runs the whole test suite; then the hostile-input parts
# under AddressSanitizer and UBSan (scripts/test-sanitizers.sh, build-asan/) and the
# compiler-only configuration (scripts/test-compiler-only.sh, build-compiler-only/).
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/build.sh
ctest --test-dir build --output-on-failure --parallel "$(nproc)" --timeout 600
./scripts/test-sanitizers.sh
./scripts/test-compiler-only.sh
