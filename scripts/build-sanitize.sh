#!/usr/bin/env bash
# Configures and builds the ASan+UBSan build of one compiler: `build-sanitize.sh gcc|clang
# [TARGET...]` (default: everything). gcc: build-asan-gcc/ with GCC 12; clang:
# build-asan-clang/ with clang 14, the fuzz targets too (RLX_FUZZ: the library carries
# libFuzzer's coverage instrumentation, so one clang build serves the sanitized suite and the
# fuzzers). Release flags (-O3, and -march=native as in the release build, so the sanitized
# code is the code that ships), no benchmarks. Prints the compiler's output only on failure.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cc=${1:?usage: build-sanitize.sh gcc|clang [TARGET...]}
shift
jobs=$(nproc 2>/dev/null || echo 2)
case $cc in
  gcc) build="$root/build-asan-gcc" compilers=(-DCMAKE_CXX_COMPILER=g++) extra=() ;;
  clang) build="$root/build-asan-clang" compilers=(-DCMAKE_CXX_COMPILER=clang++-14) extra=(-DRLX_FUZZ=ON) ;;
  *) echo "build-sanitize: unknown compiler '$cc'; expected gcc or clang" >&2; exit 2 ;;
esac
# The compiler is chosen when the folder is first configured (changing it later would make
# CMake discard the folder's cache).
[ -f "$build/CMakeCache.txt" ] && compilers=()
targets=()
for t in "$@"; do targets+=(--target "$t"); done
mkdir -p "$build"
log="$build/build.log"
if ! { cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release "${compilers[@]}" -DRLX_SANITIZE=ON \
         -DRLX_BUILD_BENCH=OFF "${extra[@]}" &&
       cmake --build "$build" -j "$jobs" "${targets[@]}"; } >"$log" 2>&1; then
  grep -E "error|Error" "$log" | head -n 40 >&2 || tail -n 40 "$log" >&2
  echo "build failed; full log in $log" >&2
  exit 1
fi
echo "built $build"
