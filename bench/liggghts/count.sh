#!/usr/bin/env bash
# Issue 3's comparison by counts instead of time: callgrind (cache and branch
# simulation) on a short run of the settled 20,000-sphere bed with the built-in
# `model hertz tangential history` and with `model demcontact tangential
# history`, in the same executable. Prints, for the pair style (inclusive of
# the contact models it calls), instructions, L1 and last-level data misses,
# mispredicted branches and callgrind's cycle estimate
#   Ir + 10 (L1 misses + mispredicts) + 100 (last-level misses),
# and the ratio demcontact / hertz. Counts do not depend on how fast the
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

count() { # model: prints the inclusive event counts of the pair style
  callgrind_count "$out/callgrind.$1" "PairGranProxy::compute_force" \
    "$exe" -in bench/liggghts/profile.in -var model "$1 tangential history" -var data "$bed" \
    -var steps "$steps" -echo none -log none
}

machine
echo "# $exe -in bench/liggghts/profile.in -var data $bed -var steps $steps, under valgrind --tool=callgrind --cache-sim=yes --branch-sim=yes"
h=$(count hertz)
d=$(count demcontact)
callgrind_table "pair style, inclusive" "built-in hertz" "$h" "$d"
