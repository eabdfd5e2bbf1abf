# Shared by the host benchmarks' scripts (sourced from the project root,
# bench/liggghts/count.sh and run.sh through bench/liggghts/common.sh,
# bench/lammps/count.sh): the machine line, and the callgrind protocol of the
# count scripts (cache and branch simulation; inclusive counts of one
# function; the table of a built-in style against demcontact).

machine() { echo "# machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | xargs)$*"; }

callgrind_events=Ir,D1mr,D1mw,DLmr,DLmw,Bcm,Bim

# callgrind_count OUT SYMBOL COMMAND...: runs COMMAND under callgrind (profile
# OUT.out, output OUT.log) and prints the inclusive Ir D1mr D1mw DLmr DLmw Bcm
# Bim of the first function whose name contains SYMBOL.
callgrind_count() {
  local f=$1 sym=$2
  shift 2
  valgrind --tool=callgrind --cache-sim=yes --branch-sim=yes --callgrind-out-file="$f.out" "$@" \
    >"$f.log" 2>&1 || { echo "run failed, see $f.log" >&2; exit 1; }
  # one line per function: the counts (with "(x%)" after non-zero ones, "." for none)
  # (awk reads to the end: an early exit would kill the annotator with SIGPIPE)
  callgrind_annotate --inclusive=yes --show="$callgrind_events" "$f.out" | sed 's/([^)]*)//g' |
    awk -v sym="$sym" 'index($0, sym) && !done {
      for (k = 1; k <= 7; k++) { v = $k; gsub(",", "", v); if (v == ".") v = 0; printf "%s ", v }
      print ""; done = 1 }'
}

# callgrind_table WHAT BUILTIN BUILTIN_COUNTS DEMCONTACT_COUNTS: the markdown
# table of instructions, L1 and last-level data misses, mispredicted branches
# and callgrind's cycle estimate Ir + 10 (L1 misses + mispredicts) + 100
# (last-level misses), and the ratio demcontact / built-in.
callgrind_table() {
  awk -v what="$1" -v builtin="$2" -v h="$3" -v d="$4" 'BEGIN {
    split(h, a, " "); split(d, b, " ")
    # a[1] Ir, a[2] D1mr, a[3] D1mw, a[4] DLmr, a[5] DLmw, a[6] Bcm, a[7] Bim
    name[1] = "instructions"; name[2] = "L1 data misses"; name[3] = "last-level data misses"
    name[4] = "mispredicted branches"; name[5] = "estimated cycles"
    for (s = 1; s <= 2; s++) {
      for (k = 1; k <= 7; k++) v[k] = (s == 1) ? a[k] : b[k]
      c[s, 1] = v[1]; c[s, 2] = v[2] + v[3]; c[s, 3] = v[4] + v[5]; c[s, 4] = v[6] + v[7]
      c[s, 5] = v[1] + 10 * (c[s, 2] + c[s, 4]) + 100 * c[s, 3]
    }
    printf "| %s | %s | demcontact | ratio |\n|---|---|---|---|\n", what, builtin
    for (k = 1; k <= 5; k++)
      printf "| %s | %.3f M | %.3f M | %.3f |\n", name[k], c[1, k] / 1e6, c[2, k] / 1e6, (c[1, k] > 0 ? c[2, k] / c[1, k] : 0)
  }'
}
