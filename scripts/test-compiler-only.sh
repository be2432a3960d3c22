#!/usr/bin/env bash
# The compiler-only configuration (-DLIGHTSHOP_WITH_RUNTIME=OFF: the compiler, lsc, the scene
# library and the language server; no GL, no image libraries) in ./build-compiler-only, and its
# tests. Run it after scripts/test.sh: the normal build's ccache holds most of its objects.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
export CCACHE_BASEDIR="$PWD"
cmake -S . -B build-compiler-only -G Ninja -DCMAKE_BUILD_TYPE=Release -DLIGHTSHOP_WERROR=ON \
  -DLIGHTSHOP_WITH_RUNTIME=OFF >/dev/null
cmake --build build-compiler-only --parallel "$(nproc)"
# The editor-package and Neovim tests, and the language server's typing test over the examples and
# the paper's programs, are the normal build's: they do not depend on the runtime, and it ran them.
ctest --test-dir build-compiler-only --output-on-failure --parallel "$(nproc)" --timeout 600 \
  -E '^lsp\.(vscode_package|neovim|robustness\.examples|robustness\.paper)$'
