#!/usr/bin/env bash
# The suite's hostile-input parts under AddressSanitizer and UndefinedBehaviorSanitizer, in
# ./build-asan: the compiler, scene, light-field and language-server tests and every fuzz corpus
# replay (the GL runtime and editor tests are left to the normal build). The language server's
# typing test runs on its own folder of half-typed programs only: over the examples and the paper's
# programs (every prefix of every file) it takes six CPU-minutes under the sanitizers, and the
# normal build runs it there. Run it after scripts/test.sh. Budget, with scripts/test-compiler-only.sh:
# 15 minutes on 2 cores from a cold cache (figures in docs/architecture.md, "Builds").
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
export CCACHE_BASEDIR="$PWD"
# -O1 without debug information keeps the instrumented build fast. Warnings are not errors here:
# the normal build checks them, and GCC 12 reports false -Wmaybe-uninitialized positives inside
# libstdc++ (std::regex) under the sanitizers.
cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1" \
  -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1" -DLIGHTSHOP_SANITIZE=ON -DLIGHTSHOP_WERROR=OFF >/dev/null
targets=(compiler_tests scene_tests lightfield_tests lsfield lsc lightshop-lsp
         lsp_protocol_test lsp_format_test lsp_workspace_test lsp_transcript_test lsp_robustness_test
         compile_fuzz_replay scene_fuzz_replay lsp_fuzz_replay lsf_fuzz_replay manifest_fuzz_replay
         trace_fuzz_replay cpu_fuzz_replay)
cmake --build build-asan --parallel "$(nproc)" --target "${targets[@]}"
export ASAN_OPTIONS=detect_leaks=0:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
# Everything those targets run; the light-field tests on real data are the slowest, and stay. The
# pixel-trace transcript's test binary is left out (the normal build runs it); the interpreter's
# hostile entry points run here through the trace and CPU fuzz replays.
ctest --test-dir build-asan --output-on-failure --parallel "$(nproc)" --timeout 900 \
  -R '^(fuzz\.|AnalyzeEdit\.|lsp\.(protocol|format|workspace|transcript|robustness\.own|stdio)|Hostile\.|Lexer|Parser|Checker|Fail\.|Golden|Codes|LscCli|Scene|Manifest|Lsf|Cli\.|Geometry|Sampler|Import|Color)' \
  -E '^lsp\.transcript\.trace_pixel$'
