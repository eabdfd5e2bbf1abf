#!/usr/bin/env bash
# Benchmark of issue 3: the 20,000-sphere settling deck (settle.in) with the
# built-in `model hertz tangential history` and with `model demcontact
# tangential history`, alternating runs in one session. Reports the cost per
# particle-step of the timed (compacted) phase, the second `run`:
#   - wall: LIGGGHTS's "Loop time" of that run / (steps * atoms);
#   - cpu:  the process's user+system CPU time spent in that run (CPU time at
#     the end minus CPU time when the first run's "Loop time" line appeared,
#     read from /proc every 0.05 s) / (steps * atoms). On a machine shared
#     with other jobs the wall time of a run varies by 25 % or more; the CPU
#     time does not count time the process waited for a core.
#
#   bash bench/liggghts/run.sh [pairs] [settle] [timed]
#
# Needs `cargo build --release --features liggghts`; the launcher is used for
# both models, so both run in the same executable.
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
tck=$(getconf CLK_TCK)

cpu_of() { # user+system CPU seconds of a live process
  awk -v t="$tck" '{ printf "%.3f", ($14 + $15) / t }' "/proc/$1/stat" 2>/dev/null || echo ""
}

echo "# machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs), load $(cut -d' ' -f1-3 /proc/loadavg)"
echo "# command: $exe -in bench/liggghts/settle.in -var model '<MODEL> tangential history' -var settle $settle -var timed $timed"
printf "%-11s %4s %6s %9s %9s %10s %10s %7s\n" model run atoms wall_s cpu_s wall_ns/ps cpu_ns/ps pair%
for p in $(seq 1 "$pairs"); do
  for model in hertz demcontact; do
    log="$out/$model-$p.log"
    : >"$log"
    timefile="$out/$model-$p.time"
    # line-buffered stdout, so the first run's "Loop time" line shows at once
    /usr/bin/time -f "%U %S" -o "$timefile" stdbuf -oL "$exe" -in bench/liggghts/settle.in \
      -var model "$model tangential history" -var settle "$settle" -var timed "$timed" \
      -echo none -log none >"$log" 2>&1 &
    tpid=$!
    # the LIGGGHTS process is the child of /usr/bin/time (stdbuf execs it)
    pid=""
    while [ -z "$pid" ] && kill -0 "$tpid" 2>/dev/null; do
      pid=$(pgrep -P "$tpid" || true)
      sleep 0.01
    done
    cpu_mark=""
    while kill -0 "$tpid" 2>/dev/null; do
      if [ -z "$cpu_mark" ] && grep -q "^Loop time" "$log"; then
        cpu_mark=$(cpu_of "$pid")
      fi
      sleep 0.05
    done
    wait "$tpid" || { echo "run failed, see $log" >&2; exit 1; }
    [ -n "$cpu_mark" ] || { echo "no settling phase seen in $log" >&2; exit 1; }
    cpu_total=$(awk '{ printf "%.3f", $1 + $2 }' "$timefile")
    line=$(grep "^Loop time" "$log" | sed -n 2p)
    wall=$(echo "$line" | awk '{print $4}')
    atoms=$(echo "$line" | awk '{print $12}')
    pair_pct=$(grep "^Pair  time" "$log" | sed -n 2p | sed 's/.*(\(.*\))/\1/')
    cpu=$(awk -v a="$cpu_total" -v b="$cpu_mark" 'BEGIN { printf "%.2f", a - b }')
    awk -v m="$model" -v p="$p" -v n="$atoms" -v w="$wall" -v c="$cpu" -v s="$timed" -v pp="$pair_pct" \
      'BEGIN { printf "%-11s %4s %6s %9.2f %9.2f %10.1f %10.1f %7.1f\n", m, p, n, w, c, w / (n * s) * 1e9, c / (n * s) * 1e9, pp }'
  done
done
