#!/usr/bin/env bash
# Builds the libFuzzer targets (clang, ASan + UBSan) into ./build-fuzz and fuzzes them.
#   scripts/fuzz.sh                     every target for 60 s each
#   scripts/fuzz.sh scene 300           one target (compile | lsf | manifest | scene | lsp | trace | cpu) for 300 s
#   scripts/fuzz.sh lsf -runs=1000000   or for a number of executions (any libFuzzer flag)
# Each run starts from the committed corpus (fuzz/corpus/TARGET; the compiler also from every test
# program) in a scratch copy, so the committed corpus stays small. Crashes are written to the
# current folder as crash-*: fix them, then add the input to fuzz/corpus/TARGET (the normal test
# build replays it as the test fuzz.TARGET).
set -euo pipefail
cd "$(dirname "$0")/.."
targets=(compile lsf manifest scene lsp trace cpu)
if [ $# -gt 0 ] && [[ " ${targets[*]} " == *" $1 "* ]]; then targets=("$1"); shift; fi
limit=${1:--max_total_time=60}
[[ "$limit" =~ ^[0-9]+$ ]] && limit="-max_total_time=$limit"
./scripts/install-deps.sh clang-14 libclang-rt-14-dev
export CCACHE_BASEDIR="$PWD"
# Line tables only: enough for the sanitizers' stack traces, at a fraction of full debug info's
# compile time.
CC=clang-14 CXX=clang++-14 cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DLIGHTSHOP_FUZZ=ON \
  "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O2 -gline-tables-only -DNDEBUG" "-DCMAKE_C_FLAGS_RELWITHDEBINFO=-O2 -gline-tables-only -DNDEBUG" \
  -DLIGHTSHOP_BUILD_TESTS=OFF >/dev/null
cmake --build build-fuzz --parallel "$(nproc)" --target "${targets[@]/%/_fuzzer}"
export ASAN_OPTIONS=detect_leaks=0:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
for t in "${targets[@]}"; do
  work=$(mktemp -d)
  cp fuzz/corpus/"$t"/* "$work"/
  if [ "$t" = compile ]; then cp tests/compiler/golden/*.lsl tests/compiler/fail/*.lsl tests/compiler/paper/*.lsl "$work"/; fi
  if [ "$t" = cpu ]; then cp tests/compiler/golden/*.lsl "$work"/; fi
  echo "== $t"
  ./build-fuzz/fuzz/"$t"_fuzzer "$work" "$limit" -max_len=8192 -timeout=10 -rss_limit_mb=4096 -print_final_stats=1 "${@:2}" \
    2>&1 | grep -E "^(#[0-9]+ +DONE|stat::number_of_executed_units|stat::peak_rss|==[0-9]+==ERROR|SUMMARY|artifact_prefix|Test unit written)" || true
  rm -rf "$work"
done
