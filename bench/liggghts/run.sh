#!/usr/bin/env bash
# Benchmark of issue 3: the 20,000-sphere settling deck with the built-in
# `model hertz tangential history` and with `model demcontact tangential
# history`, alternating runs in one session (wall time varies ~25 % between
# runs on a shared machine). Reports the per-particle-step cost of the timed
# (compacted) phase, i.e. the loop time of the second `run` / (5000 * 20000).
#
#   bash bench/liggghts/run.sh [pairs] [settle] [timed]
#
# Needs `cargo build --release --features liggghts` (the launcher is used for
# both models, so both run in the same executable).
set -euo pipefail
cd "$(dirname "$0")/../.."
pairs=${1:-2}
settle=${2:-15000}
timed=${3:-5000}
target=${CARGO_TARGET_DIR:-target}
exe="$target/release/demcontact-liggghts"
[ -x "$exe" ] || { echo "build first: cargo build --release --features liggghts" >&2; exit 1; }
out=${BENCH_OUT:-bench/liggghts/results}
mkdir -p "$out"
echo "# machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs)"
echo "# command: $exe -in bench/liggghts/settle.in -var model <MODEL> -var settle $settle -var timed $timed"
printf "%-12s %5s %12s %12s %12s\n" model run atoms loop_s ns_per_particle_step
for p in $(seq 1 "$pairs"); do
  for model in hertz demcontact; do
    log="$out/$model-$p.log"
    "$exe" -in bench/liggghts/settle.in -var model "$model tangential history" \
      -var settle "$settle" -var timed "$timed" -echo none -log none -screen "$log" >/dev/null 2>&1 \
      || { echo "run failed, see $log" >&2; exit 1; }
    # second "Loop time" line = timed phase
    loop=$(grep "^Loop time" "$log" | sed -n 2p | awk '{print $4}')
    atoms=$(grep "^Loop time" "$log" | sed -n 2p | awk '{print $12}')
    pair_pct=$(grep "^Pair  time" "$log" | sed -n 2p | sed 's/.*(\(.*\))/\1/')
    ns=$(awk -v t="$loop" -v n="$atoms" -v s="$timed" 'BEGIN { printf "%.1f", t / (n * s) * 1e9 }')
    printf "%-12s %5s %12s %12s %12s  pair %s %%\n" "$model" "$p" "$atoms" "$loop" "$ns" "$pair_pct"
  done
done
