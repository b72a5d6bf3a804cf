#!/usr/bin/env bash
# The default test suite (ctest -LE slow) under AddressSanitizer + UndefinedBehaviorSanitizer:
# `test-sanitize.sh gcc|clang` (default clang). Installs what is missing (clang 14 and its
# runtime for clang), builds build-asan-<compiler>/ (scripts/build-sanitize.sh) and runs the
# suite; with clang that includes the fuzz-regress tests (fuzz/regressions/). Every report
# is fatal and also written to build-asan-<compiler>/sanitizer-reports/, so a report of an
# rlx that a test started and whose output it discarded still fails this script.
# Prints the wall time of the build and of the suite (docs/reliability.md).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cc=${1:-clang}
jobs=$(nproc 2>/dev/null || echo 2)
[ "$cc" = clang ] && export RLX_WITH_CLANG=1
"$root/scripts/install-deps.sh"
t0=$(date +%s)
"$root/scripts/build-sanitize.sh" "$cc"
t1=$(date +%s)
build="$root/build-asan-$cc"
reports="$build/sanitizer-reports"
rm -rf "$reports"
mkdir -p "$reports"
cd "$build"
rc=0
ctest --output-on-failure -LE slow -j "$jobs" || rc=$?
t2=$(date +%s)
echo "test-sanitize $cc: build $((t1 - t0)) s, suite $((t2 - t1)) s"
if [ -n "$(ls -A "$reports")" ]; then
  echo "test-sanitize $cc: sanitizer reports in $reports:" >&2
  for f in "$reports"/*; do echo "== $f" >&2; head -n 40 "$f" >&2; done
  rc=1
fi
exit $rc
