#!/usr/bin/env bash
# Benchmark: the 20,000-sphere settling deck (settle.in) with the
# built-in `model hertz tangential history` and with `model demcontact
# tangential history`, in one session. Reports the cost per particle-step of
# the timed (compacted) phase, the second `run`:
#   - wall: LIGGGHTS's "Loop time" of that run / (steps * atoms);
#   - cpu:  the process's user+system CPU time spent in that run (CPU time at
#     the end minus CPU time when the first run's "Loop time" line appeared,
#     read from /proc every 0.05 s) / (steps * atoms). On a machine shared
#     with other jobs the wall time of a run varies by 25 % or more; the CPU
#     time does not count time the process waited for a core;
#   - contacts: particle-particle contacts at the end of the run (the two
#     laws settle slightly different beds).
#
#   bash bench/liggghts/run.sh [pairs] [settle] [timed]
#
# BENCH_MODE=sequential (default): hertz, then demcontact, alternating.
# BENCH_MODE=concurrent: each pair runs hertz and demcontact at the same time,
#   pinned to cores 0 and 1 (swapped in every other pair), so both see the
#   same machine: on this shared VM the speed of a core drifts by several
#   per cent between minutes, which moves the ratio of sequential runs.
#
# Needs `cargo build --release -p demcontact-liggghts`; the launcher is used for
# both models, so both run in the same executable.
set -euo pipefail
cd "$(dirname "$0")/../.."
pairs=${1:-2}
settle=${2:-15000}
timed=${3:-5000}
mode=${BENCH_MODE:-sequential}
case $mode in sequential | concurrent) ;; *) echo "BENCH_MODE must be sequential or concurrent" >&2; exit 2 ;; esac
. bench/liggghts/common.sh
tck=$(getconf CLK_TCK)

cpu_of() { # user+system CPU seconds of a live process
  awk -v t="$tck" '{ printf "%.3f", ($14 + $15) / t }' "/proc/$1/stat" 2>/dev/null || echo ""
}

declare -A tpid pid mark

start() { # model tag [core]: starts one run in the background
  local model=$1 tag=$2 core=${3:-}
  local log="$out/$tag.log" pin=()
  : >"$log"
  [ -n "$core" ] && pin=(taskset -c "$core")
  # line-buffered stdout, so the first run's "Loop time" line shows at once
  /usr/bin/time -f "%U %S" -o "$out/$tag.time" "${pin[@]}" stdbuf -oL "$exe" -in bench/liggghts/settle.in \
    -var model "$model tangential history" -var settle "$settle" -var timed "$timed" \
    -echo none -log none >"$log" 2>&1 &
  tpid[$tag]=$!
  pid[$tag]=""
  mark[$tag]=""
}

watch() { # tag...: waits for the runs, marking CPU time at the end of settling
  local busy=1 t p
  while [ $busy = 1 ]; do
    busy=0
    for t in "$@"; do
      kill -0 "${tpid[$t]}" 2>/dev/null || continue
      busy=1
      if [ -z "${pid[$t]}" ]; then
        # the LIGGGHTS process is the child of /usr/bin/time (taskset and
        # stdbuf exec it; its own children are MPI helpers)
        pid[$t]=$(pgrep -P "${tpid[$t]}" | head -1 || true)
      fi
      if [ -n "${pid[$t]}" ] && [ -z "${mark[$t]}" ] && grep -q "^Loop time" "$out/$t.log"; then
        mark[$t]=$(cpu_of "${pid[$t]}")
      fi
    done
    sleep 0.05
  done
  for t in "$@"; do
    wait "${tpid[$t]}" || { echo "run failed, see $out/$t.log" >&2; exit 1; }
    [ -n "${mark[$t]}" ] || { echo "no settling phase seen in $out/$t.log" >&2; exit 1; }
  done
}

report() { # model tag [label]
  local model=$1 tag=$2 label=${3:-$2} log="$out/$2.log"
  local cpu_total line wall atoms pair_pct cpu contacts
  cpu_total=$(awk '{ printf "%.3f", $1 + $2 }' "$out/$tag.time")
  line=$(grep "^Loop time" "$log" | sed -n 2p)
  wall=$(echo "$line" | awk '{print $4}')
  atoms=$(echo "$line" | awk '{print $12}')
  pair_pct=$(grep "^Pair  time" "$log" | sed -n 2p | sed 's/.*(\(.*\))/\1/')
  cpu=$(awk -v a="$cpu_total" -v b="${mark[$tag]}" 'BEGIN { printf "%.2f", a - b }')
  # last thermo line before the second "Loop time": step atoms ke contacts
  contacts=$(awk '/^Loop time/ { n++; if (n == 2) { print last; exit } } NF == 4 && $1 ~ /^[0-9]+$/ { last = $4 }' "$log")
  awk -v m="$model" -v tag="$label" -v n="$atoms" -v w="$wall" -v c="$cpu" -v s="$timed" -v pp="$pair_pct" -v k="$contacts" \
    'BEGIN { printf "%-11s %-14s %6s %9.2f %9.2f %10.1f %10.1f %7.1f %9s\n", m, tag, n, w, c, w / (n * s) * 1e9, c / (n * s) * 1e9, pp, k }'
}

machine ", load $(cut -d' ' -f1-3 /proc/loadavg)"
echo "# mode: $mode; command: $exe -in bench/liggghts/settle.in -var model '<MODEL> tangential history' -var settle $settle -var timed $timed"
printf "%-11s %-14s %6s %9s %9s %10s %10s %7s %9s\n" model run atoms wall_s cpu_s wall_ns/ps cpu_ns/ps pair% contacts
for p in $(seq 1 "$pairs"); do
  if [ "$mode" = concurrent ]; then
    ch=$(((p + 1) % 2))
    start hertz "hertz-$p" "$ch"
    start demcontact "demcontact-$p" $((1 - ch))
    watch "hertz-$p" "demcontact-$p"
    report hertz "hertz-$p" "$p (core $ch)"
    report demcontact "demcontact-$p" "$p (core $((1 - ch)))"
  else
    for model in hertz demcontact; do
      start "$model" "$model-$p"
      watch "$model-$p"
      report "$model" "$model-$p" "$p"
    done
  fi
done
