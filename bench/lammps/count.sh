#!/usr/bin/env bash
# LAMMPS: demcontact against the built-in `pair_style granular hertz/material
# ... damping tsuji tangential mindlin` by counts (the protocol of
# bench/liggghts/count.sh): callgrind (cache and branch simulation) on a short
# run of a settled bed of 20,000 spheres, in the same executable. Prints, for
# the pair style's compute (inclusive of what it calls), instructions, L1 and
# last-level data misses, mispredicted branches and callgrind's cycle estimate
# Ir + 10 (L1 misses + mispredicts) + 100 (last-level misses), and the ratio
# demcontact / granular.
#
#   bash bench/lammps/count.sh [steps] [bed.data]
#
# The bed is written by bed.in (15,000 settling steps with the built-in
# style) when the file does not exist. Needs valgrind and
# `cargo build --release -p demcontact-lammps` (or set CARGO_TARGET_DIR).
set -euo pipefail
cd "$(dirname "$0")/../.."
steps=${1:-40}
command -v valgrind >/dev/null || { echo "needs valgrind: apt-get install -y valgrind" >&2; exit 1; }
target=${CARGO_TARGET_DIR:-target}
exe="$target/release/demcontact-lammps"
[ -x "$exe" ] || { echo "build first: cargo build --release -p demcontact-lammps" >&2; exit 1; }
out=${BENCH_OUT:-bench/lammps/results}
mkdir -p "$out"
reg=tests/lammps/registered.in
bed=${2:-$out/bed.data}
if [ ! -f "$bed" ]; then
  echo "# writing the settled bed $bed (15,000 steps of 20,000 spheres, several minutes)"
  "$exe" -in bench/lammps/bed.in -var register "$reg" -var n 25 -var settle 15000 -var data "$bed" \
    -echo none -log none >"$out/bed.log" 2>&1 || { echo "writing the bed failed, see $out/bed.log" >&2; exit 1; }
fi
events=Ir,D1mr,D1mw,DLmr,DLmw,Bcm,Bim
count() { # pair, symbol: the inclusive event counts of the pair style's compute
  local f="$out/callgrind.$1.out"
  valgrind --tool=callgrind --cache-sim=yes --branch-sim=yes --callgrind-out-file="$f" \
    "$exe" -in bench/lammps/profile.in -var register "$reg" -var data "$bed" -var pair "$1" \
    -var steps "$steps" -echo none -log none >"$out/callgrind.$1.log" 2>&1 ||
    { echo "run failed, see $out/callgrind.$1.log" >&2; exit 1; }
  callgrind_annotate --inclusive=yes --show="$events" "$f" | sed 's/([^)]*)//g' |
    awk -v sym="$2" 'index($0, sym) && !done {
      for (k = 1; k <= 7; k++) { v = $k; gsub(",", "", v); if (v == ".") v = 0; printf "%s ", v }
      print ""; done = 1 }'
}
echo "# machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs)"
echo "# $exe -in bench/lammps/profile.in -var data $bed -var steps $steps, under valgrind --tool=callgrind --cache-sim=yes --branch-sim=yes"
g=$(count granular "PairGranular::compute")
d=$(count demcontact "PairDemContact::compute")
awk -v h="$g" -v d="$d" 'BEGIN {
  split(h, a, " "); split(d, b, " ")
  name[1] = "instructions"; name[2] = "L1 data misses"; name[3] = "last-level data misses"
  name[4] = "mispredicted branches"; name[5] = "estimated cycles"
  for (s = 1; s <= 2; s++) {
    for (k = 1; k <= 7; k++) v[k] = (s == 1) ? a[k] : b[k]
    c[s, 1] = v[1]; c[s, 2] = v[2] + v[3]; c[s, 3] = v[4] + v[5]; c[s, 4] = v[6] + v[7]
    c[s, 5] = v[1] + 10 * (c[s, 2] + c[s, 4]) + 100 * c[s, 3]
  }
  printf "| pair style compute, inclusive | built-in granular | demcontact | ratio |\n|---|---|---|---|\n"
  for (k = 1; k <= 5; k++)
    printf "| %s | %.3f M | %.3f M | %.3f |\n", name[k], c[1, k] / 1e6, c[2, k] / 1e6, (c[1, k] > 0 ? c[2, k] / c[1, k] : 0)
}'
