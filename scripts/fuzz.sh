#!/usr/bin/env bash
# Runs each libFuzzer target of fuzz/ for SECONDS (default 60) from its seed corpus, and prints
# executions, executions/s and the corpus size per target, then the totals. Exits 1 on a
# finding (a crash, sanitizer report, uncaught exception, timeout or over 1 GB); the input
# that caused it is left in build-asan-clang/fuzz/findings/<target>/ (to keep it as a
# regression case, copy it to fuzz/regressions/<target>/: the fuzz-regress tests replay it).
#
#   scripts/fuzz.sh [SECONDS]          all targets (docs/reliability.md)
#   RLX_FUZZ_TARGETS="fuzz_csv fuzz_expression" scripts/fuzz.sh 600
#   RLX_FUZZ_SEED=1 scripts/fuzz.sh 60    libFuzzer's -seed (CI: the same mutations each run)
#
# Builds the clang ASan+UBSan build with the fuzz targets (scripts/test-sanitize.sh clang
# builds the same folder) when needed. The working corpus in build-asan-clang/fuzz/corpus/
# grows across runs, so repeated runs continue a campaign. No target reads or writes a file
# per input; the seeds are the shipped scenarios and tables and the checkpoints and CSVs of
# tiny trainings made here once.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
secs=${1:-60}
build="$root/build-asan-clang"
jobs=$(nproc 2>/dev/null || echo 2)
targets=(fuzz_scenario fuzz_grid fuzz_overrides fuzz_expression fuzz_safetensors fuzz_csv)
[ -n "${RLX_FUZZ_TARGETS:-}" ] && read -ra targets <<<"$RLX_FUZZ_TARGETS"

# The rlx that trains the checkpoint seeds: this build's, or RLX_BIN (any rlx of this
# checkout writes the same format).
rlx=${RLX_BIN:-$build/rlx}
RLX_WITH_CLANG=1 "$root/scripts/install-deps.sh"
if [ -n "${RLX_BIN:-}" ]; then
  "$root/scripts/build-sanitize.sh" clang fuzz_targets >/dev/null
else
  "$root/scripts/build-sanitize.sh" clang fuzz_targets rlx >/dev/null
fi

# Seeds, made once per build folder.
seeds="$build/fuzz/seeds"
if [ ! -f "$seeds/.done" ]; then
  rm -rf "$seeds"
  mkdir -p "$seeds"/{fuzz_scenario,fuzz_grid,fuzz_safetensors,fuzz_csv}
  # Not the crane's: building one compiles a MuJoCo model (the library's XML compiler, not
  # rlx code), seconds under ASan, and its reproduction grid builds 15 of them, which ran into
  # the 25 s timeout and slowed the YAML targets to a few executions/s. The crane's
  # parameters go through the same schema reader as every other plant's.
  while IFS= read -r f; do
    flat=$(echo "${f#"$root"/scenarios/}" | tr / _)
    cp "$f" "$seeds/fuzz_scenario/$flat"
    cp "$f" "$seeds/fuzz_grid/$flat"
  done < <(find "$root/scenarios" -name '*.yaml' -not -path '*/scenarios/crane/*' | sort)
  cp "$root"/results/golden/*.csv "$seeds/fuzz_csv/"
  # Tiny trainings (a few hundred steps, small networks): their checkpoints and CSVs.
  runs="$build/fuzz/seed-runs"
  rm -rf "$runs"
  tiny=(--set train.steps=300 --set "train.seeds=[0]" --set "train.eval={every: 150, episodes: 1}")
  "$rlx" train "$root/scenarios/cartpole/gym_q_learning.yaml" --out "$runs/q" --quiet >/dev/null "${tiny[@]}"
  "$rlx" train "$root/scenarios/pendulum/gym_sac.yaml" --out "$runs/sac" --quiet >/dev/null "${tiny[@]}" \
    --set "learner.hidden=[8]"
  "$rlx" train "$root/scenarios/pendulum/gym_ppo.yaml" --out "$runs/ppo" --quiet >/dev/null "${tiny[@]}" \
    --set "learner.hidden=[8]" --set learner.n_steps=64 --set learner.batch_size=32
  for kind in q sac ppo; do
    find "$runs/$kind" -name checkpoint.safetensors -exec cp {} "$seeds/fuzz_safetensors/$kind.safetensors" \;
    find "$runs/$kind" -name '*.csv' | while IFS= read -r c; do cp "$c" "$seeds/fuzz_csv/${kind}_$(basename "$c")"; done
  done
  touch "$seeds/.done"
fi
seed_dirs() {
  case $1 in
    fuzz_overrides | fuzz_expression) echo "$root/fuzz/seeds/$1" ;;
    *) echo "$seeds/$1" ;;
  esac
  [ -d "$root/fuzz/regressions/$1" ] && echo "$root/fuzz/regressions/$1"
  return 0
}

status=0 total_execs=0 total_secs=0
printf '%-18s %8s %12s %10s %8s %8s  %s\n' target seconds executions exec/s corpus rss_mb result
for t in "${targets[@]}"; do
  corpus="$build/fuzz/corpus/$t" findings="$build/fuzz/findings/$t" log="$build/fuzz/$t.log"
  mkdir -p "$corpus" "$findings"
  mapfile -t dirs < <(seed_dirs "$t")
  start=$(date +%s)
  rc=0
  "$build/fuzz/$t" "$corpus" "${dirs[@]}" -max_total_time="$secs" -timeout=25 -rss_limit_mb=1024 \
    ${RLX_FUZZ_SEED:+-seed="$RLX_FUZZ_SEED"} \
    -print_final_stats=1 -artifact_prefix="$findings/" >"$log" 2>&1 || rc=$?
  wall=$(($(date +%s) - start))
  stat() { sed -n "s/^stat::$1: *//p" "$log" | tail -n 1; }
  execs=$(stat number_of_executed_units) rate=$(stat average_exec_per_sec) rss=$(stat peak_rss_mb)
  result=ok
  if [ "$rc" -ne 0 ]; then
    result="FINDING (exit $rc): $(grep -m1 -E 'ERROR|==[0-9]+==|deadly|timeout|out-of-memory' "$log" || true)"
    status=1
  fi
  printf '%-18s %8s %12s %10s %8s %8s  %s\n' "$t" "$wall" "${execs:-?}" "${rate:-?}" \
    "$(find "$corpus" -type f | wc -l)" "${rss:-?}" "$result"
  [ "$rc" -ne 0 ] && { echo "  log: $log; input: $(ls -t "$findings" | head -n 1)"; tail -n 30 "$log" | sed 's/^/  | /'; }
  total_execs=$((total_execs + ${execs:-0})) total_secs=$((total_secs + wall))
done
printf '%-18s %8s %12s %10s\n' total "$total_secs" "$total_execs" "$((total_execs / (total_secs > 0 ? total_secs : 1)))"
exit $status
