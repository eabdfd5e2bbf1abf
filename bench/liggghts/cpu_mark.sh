#!/usr/bin/env bash
# Called by pairs.in through LIGGGHTS's `shell` (system(): sh -c "bash cpu_mark.sh ...").
# Appends "LABEL CPU_S TICKS_S WALL_S COMM PID" to FILE for the LIGGGHTS process,
# the first ancestor of this script that is not a shell:
#   CPU_S   the time its main thread has run on a CPU (/proc/PID/schedstat, first
#           field, ns: exact, and current, since the process is waiting in system());
#   TICKS_S its user+system CPU time (/proc/PID/stat fields 14 and 15, its own, not
#           its children's; clock-tick resolution, 10 ms), as a cross-check;
#   WALL_S  the wall clock.
#   bash cpu_mark.sh FILE LABEL
set -euo pipefail
file=$1 label=$2
pid=$PPID
while :; do
  comm=$(cat "/proc/$pid/comm")
  case $comm in sh | dash | bash) pid=$(awk '{ print $4 }' "/proc/$pid/stat") ;; *) break ;; esac
done
ns=$(awk '{ print $1 }' "/proc/$pid/schedstat")
wall=$(date +%s.%N)
# the comm field (2) may hold spaces: read the fields after its closing ")"
tck=$(getconf CLK_TCK)
sed 's/.*) //' "/proc/$pid/stat" |
  awk -v t="$tck" -v l="$label" -v c="$comm" -v p="$pid" -v ns="$ns" -v w="$wall" \
    '{ printf "%s %.6f %.2f %s %s %s\n", l, ns / 1e9, ($12 + $13) / t, w, c, p }' >>"$file"
