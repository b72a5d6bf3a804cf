#!/usr/bin/env bash
# Replays the kept regression inputs of one fuzz target: `replay.sh TARGET DIR`. A libFuzzer
# binary given files runs each once and exits non-zero on a crash, a sanitizer report, a
# timeout or over 1 GB.
set -euo pipefail
target=$1 dir=$2
shopt -s nullglob
inputs=("$dir"/*)
[ ${#inputs[@]} -eq 0 ] && { echo "replay: no inputs in $dir" >&2; exit 1; }
exec "$target" -timeout=25 -rss_limit_mb=1024 "${inputs[@]}"
