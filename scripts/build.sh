#!/usr/bin/env bash
# Configures and builds rlx (Release) in ./build; prints the compiler's output only on failure.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
jobs=$(nproc 2>/dev/null || echo 2)
log="$root/build/build.log"
mkdir -p "$root/build"
if ! { cmake -S "$root" -B "$root/build" -DCMAKE_BUILD_TYPE=Release &&
       cmake --build "$root/build" -j "$jobs"; } >"$log" 2>&1; then
  grep -E "error|Error" "$log" | head -n 40 >&2 || tail -n 40 "$log" >&2
  echo "build failed; full log in $log" >&2
  exit 1
fi
echo "built $root/build/rlx"
