#!/usr/bin/env bash
# ../shared/anchors/vs_rltools.sh with CPU time (user + sys) in place of wall time: the same
# cases, the same rlx --set keys (read from that script) and RLtools binaries, run
# alternately, ratio per pair and the median over N rounds. On a shared machine whose load
# exceeds its cores, wall time mostly measures waiting for a core; CPU time of a
# single-threaded process does not (cache and frequency effects of the neighbours remain).
#
# Usage (from the rlx checkout): bench/vs_rltools_cpu.sh [CASE ...] [N=3]
#   CASE in sac td3 ppo sac256 (default: all). RLX=path/to/rlx (default build/rlx).
set -uo pipefail
anchor=$(cd "$(dirname "$0")/../.." && pwd)/shared/anchors/vs_rltools.sh
# ANCHOR=path/to/vs_rltools.sh when the shared folder is not beside the checkout.
anchor=${ANCHOR:-$anchor}
[ -f "$anchor" ] || { echo "no anchor script at $anchor (set ANCHOR=)"; exit 2; }
here=$(dirname "$anchor")
RLX=${RLX:-build/rlx}
N=3; cases=()
for a in "$@"; do case $a in N=*) N=${a#N=};; *) cases+=("$a");; esac; done
[ ${#cases[@]} -gt 0 ] || cases=(sac td3 ppo sac256)
[ -x "$RLX" ] || { echo "no rlx at $RLX (set RLX=)"; exit 2; }
# The SAC, TD3, PPO and SAC256 --set arrays, exactly as the anchor script defines them.
eval "$(sed -n '/^SAC=(/,/^secs()/p' "$anchor" | sed '$d')"
work=$(mktemp -d)
cpu() { /usr/bin/time -f "%U %S" -o "$work/time" "$@" >"$work/log" 2>&1 ||
  { echo "failed: $*" >&2; tail -3 "$work/log" >&2; }
  awk '{printf "%.3f", $1 + $2}' "$work/time"; }
# A fresh --out per round: rlx train refuses a directory that already holds a run (the
# anchor script reuses one, so its rounds after the first fail against today's rlx).
rlx_run() { local scen=$1; shift; local s=(); for k in "$@"; do s+=(--set "$k"); done
  rm -rf "$work/rlx"
  cpu "$RLX" train "scenarios/pendulum/$scen" --seed 0 --out "$work/rlx" "${s[@]}"; }
rlt_run() { (cd "$work" && cpu env -u OPENBLAS_CORETYPE -u OPENBLAS_L2_SIZE OPENBLAS_NUM_THREADS=1 "$here/rltools/$1"); }
for c in "${cases[@]}"; do
  case $c in
    sac) scen=gym_sac.yaml; sets=("${SAC[@]}"); bin=sac_10k;;
    td3) scen=gym_td3.yaml; sets=("${TD3[@]}"); bin=td3_20k_evals;;
    ppo) scen=gym_ppo.yaml; sets=("${PPO[@]}"); bin=ppo_307k;;
    sac256) scen=gym_sac.yaml; sets=("${SAC256[@]}"); bin=sac256_5k;;
    *) echo "unknown case $c"; exit 2;;
  esac
  ratios=()
  for r in $(seq 1 "$N"); do
    a=$(rlx_run "$scen" "${sets[@]}"); b=$(rlt_run "$bin")
    q=$(awk -v a="$a" -v b="$b" 'BEGIN{printf "%.3f", a / b}'); ratios+=("$q")
    printf '%-7s round %d  rlx %6.2f s CPU  RLtools %6.2f s CPU  rlx/RLtools %s\n' "$c" "$r" "$a" "$b" "$q"
  done
  med=$(printf '%s\n' "${ratios[@]}" | sort -n | awk '{a[NR]=$1} END{print a[int((NR+1)/2)]}')
  echo "$c: median rlx/RLtools $med over $N rounds (CPU time)"
done
rm -rf "$work"
