#!/usr/bin/env bash
# The comparison by counts instead of time: callgrind (cache and branch
# simulation) on a short run of the settled 20,000-sphere bed with the built-in
# `model hertz tangential history` and with `model demcontact tangential
# history`, in the same executable. Prints, for the pair style (inclusive of
# the contact models it calls), instructions, L1 and last-level data misses,
# mispredicted branches and callgrind's cycle estimate
#   Ir + 10 (L1 misses + mispredicts) + 100 (last-level misses),
# and the ratio demcontact / hertz; the same for the whole step (LIGGGHTS's
# Verlet::run inclusive: pair, walls, neighbour lists, integration).
# COUNT_A / COUNT_B ("model|options") choose the two runs compared, e.g.
#   COUNT_A="demcontact|" COUNT_B="demcontact|integration step_average"
# (default: "hertz|" against "demcontact|"). Counts do not depend on how fast the
# (shared, drifting) machine is at the moment; they do not see latency
# chains, so they complement run.sh, not replace it.
#
#   bash bench/liggghts/count.sh [steps] [bed.data]
#
# The bed is written by bed.in (15,000 settling steps with hertz) when the
# file does not exist. Needs valgrind (apt-get install -y valgrind) and
# `cargo build --release -p demcontact-liggghts`.
set -euo pipefail
cd "$(dirname "$0")/../.."
steps=${1:-40}
command -v valgrind >/dev/null || { echo "needs valgrind: apt-get install -y valgrind" >&2; exit 1; }
. bench/liggghts/common.sh
bed=${2:-$out/bed.data}
if [ ! -f "$bed" ]; then
  echo "# writing the settled bed $bed (15,000 steps, a few minutes)"
  "$exe" -in bench/liggghts/bed.in -var model "hertz tangential history" -var settle 15000 \
    -var timed 0 -var data "$bed" -echo none -log none >"$out/bed.log" 2>&1 ||
    { echo "writing the bed failed, see $out/bed.log" >&2; exit 1; }
fi

events=Ir,D1mr,D1mw,DLmr,DLmw,Bcm,Bim
count() { # "model|options" function: prints the inclusive event counts of the function
  local model=${1%%|*} opts=${1#*|}
  local tag; tag=$(echo "$model $opts" | tr -c 'a-z0-9\n' '_')
  local f="$out/callgrind.$tag.out"
  if [ ! -f "$f.done" ]; then
    local extra=()
    [ -z "$opts" ] || extra=(-var opts "$opts")
    valgrind --tool=callgrind --cache-sim=yes --branch-sim=yes --callgrind-out-file="$f" \
      "$exe" -in bench/liggghts/profile.in -var model "$model tangential history" "${extra[@]}" \
      -var data "$bed" -var steps "$steps" -echo none -log none >"$out/callgrind.$tag.log" 2>&1 ||
      { echo "run failed, see $out/callgrind.$tag.log" >&2; exit 1; }
    touch "$f.done"
  fi
  # one line per function: the counts (with "(x%)" after non-zero ones, "." for none)
  # (awk reads to the end: an early exit would kill the annotator with SIGPIPE)
  callgrind_annotate --inclusive=yes --show="$events" "$f" | sed 's/([^)]*)//g' |
    awk -v fn="$2" 'index($0, fn) && !done {
      for (k = 1; k <= 7; k++) { v = $k; gsub(",", "", v); if (v == ".") v = 0; printf "%s ", v }
      print ""; done = 1 }'
}

machine
echo "# $exe -in bench/liggghts/profile.in -var data $bed -var steps $steps, under valgrind --tool=callgrind --cache-sim=yes --branch-sim=yes"
A=${COUNT_A:-hertz|}
B=${COUNT_B:-demcontact|}
rm -f "$out"/callgrind.*.done
table() { # title function
h=$(count "$A" "$2")
d=$(count "$B" "$2")
awk -v h="$h" -v d="$d" -v title="$1" -v na="${A%%|*} ${A#*|}" -v nb="${B%%|*} ${B#*|}" 'BEGIN {
  split(h, a, " "); split(d, b, " ")
  # a[1] Ir, a[2] D1mr, a[3] D1mw, a[4] DLmr, a[5] DLmw, a[6] Bcm, a[7] Bim
  name[1] = "instructions"; name[2] = "L1 data misses"; name[3] = "last-level data misses"
  name[4] = "mispredicted branches"; name[5] = "estimated cycles"
  for (s = 1; s <= 2; s++) {
    for (k = 1; k <= 7; k++) v[k] = (s == 1) ? a[k] : b[k]
    c[s, 1] = v[1]; c[s, 2] = v[2] + v[3]; c[s, 3] = v[4] + v[5]; c[s, 4] = v[6] + v[7]
    c[s, 5] = v[1] + 10 * (c[s, 2] + c[s, 4]) + 100 * c[s, 3]
  }
  printf "| %s | %s | %s | ratio |\n|---|---|---|---|\n", title, na, nb
  for (k = 1; k <= 5; k++)
    printf "| %s | %.3f M | %.3f M | %.3f |\n", name[k], c[1, k] / 1e6, c[2, k] / 1e6, (c[1, k] > 0 ? c[2, k] / c[1, k] : 0)
}'
}
table "pair style, inclusive" "PairGranProxy::compute_force"
echo
table "whole step (Verlet::run), inclusive" "Verlet::run"
rm -f "$out"/callgrind.*.done
