#!/usr/bin/env bash
# The time-to-solution benchmark in the real LIGGGHTS (a benchmark, not a
# test): CPU time of the run against the error in e, `integration point` and
# `integration step_average`, at a sweep of time steps.
#
# Each run (pairs.in) holds TTS_PAIRS independent head-on pairs of equal spheres
# (R = 5 mm, 2500 kg/m^3, E = 5 MPa, nu = 0.45, approach speed 1 m/s, requested
# e = 0.5, force criterion, `tangential history`) on a lattice, far enough apart
# not to interact; pair p starts with the surface gap (3 + (p - 1/2)/TTS_PAIRS)
# v dt, so the first touch falls at TTS_PAIRS different phases of a step. dt =
# t_c/N for N in TTS_STEPS, t_c the contact time of the collision from the core
# (`demcontact collide ... --json`, its reference solution). The run lasts the
# approach, 1.5 t_c and 10 steps; every pair must have separated by then (checked).
#
# Per run: steps; CPU seconds of the timed loop (the LIGGGHTS process's main
# thread on a CPU, /proc/PID/schedstat, read before and after the loop: see
# cpu_mark.sh; the init and the law's calibration are done by a `run 0`
# before it); LIGGGHTS's "Loop time" (wall) of the same loop; the worst and
# mean |e - 0.5| over the pairs. Then, per law, the CPU time each mode needs for
# worst |e - 0.5| <= 1e-3 and 1e-4 (tts.py), the SVG plot (gnuplot), and the
# core's fixed-step prediction (bench/liggghts/host_prediction.rs) for pairs 1
# and TTS_PAIRS/2 of every run, against the host's e. A count phase gives the
# cost that the machine's load does not blur: the instructions of the timed loop
# under callgrind at a few N, both modes; the summary derives the instructions each
# mode needs for the targets from them (and the N needed, from the sweep's errors).
#
#   bash bench/liggghts/time_to_solution.sh
#
# Environment: TTS_LAWS (default "tsuji linear hertz"), TTS_STEPS (steps per
# contact, default "5 7 10 14 20 28 40 56 80 110 160 220 320 450 640 900 1280 1800 2560 3600 5120",
# about sqrt(2) apart),
# TTS_PAIRS (a cube, default 4096 = 16^3), TTS_REPEATS (runs of each mode and
# dt, alternating the modes, default 3: the table takes the least CPU time, the
# spread is reported; the e of the pairs must not change), CARGO_TARGET_DIR (the build with the
# plugin, default target), BENCH_OUT (default bench/liggghts/results), TTS_NICE
# (default 10), TTS_COUNT_STEPS (the N of the count phase, default "10 40 160 1280"),
# TTS_PHASES (default "sweep count summary": the sweep writes tts.dat, the count
# phase counts.dat, the summary reads both). Runs one LIGGGHTS job at a time (one core).
# Needs: cargo build --release -p demcontact-liggghts (the launcher), cargo build
# --release (the demcontact CLI) and cargo build --release --example
# host_prediction (both in target/), gnuplot for the SVG.
set -euo pipefail
cd "$(dirname "$0")/../.."
. bench/liggghts/common.sh
laws=${TTS_LAWS:-tsuji linear hertz}
sweep=${TTS_STEPS:-5 7 10 14 20 28 40 56 80 110 160 220 320 450 640 900 1280 1800 2560 3600 5120}
pairs=${TTS_PAIRS:-4096}
repeats=${TTS_REPEATS:-3}
count_steps=${TTS_COUNT_STEPS:-10 40 160 1280}
phases=${TTS_PHASES:-sweep count summary}
nice_level=${TTS_NICE:-10}
cli=target/release/demcontact
predict=target/release/examples/host_prediction
for b in "$cli" "$predict"; do
  [ -x "$b" ] || { echo "build first: cargo build --release && cargo build --release --example host_prediction ($b missing)" >&2; exit 1; }
done
side=$(awk -v n="$pairs" 'BEGIN { s = int(n ^ (1 / 3) + 0.5); if (s ^ 3 != n) exit 1; print s }') ||
  { echo "TTS_PAIRS must be a cube (8, 27, ..., 4096)" >&2; exit 2; }
dir="$out/tts"
mkdir -p "$dir"

young=5e6 poisson=0.45 radius=0.005 density=2500 speed=1 e=0.5 mu=0.5
linear_k=2e4 # law linear's stiffness [N/m]; host_prediction.rs uses the same

law_opts() { # law integration: the options after "model demcontact tangential history"
  local o="law $1 separation force integration $2"
  case $1 in
    linear) o+=" stiffness $linear_k" ;;
    hertz) o+=" reference_speed $speed" ;;
  esac
  echo "$o"
}

contact_time() { # law: t_c [s] of the collision, the core's reference solution
  local material=(--young "$young" --poisson "$poisson")
  # (linear: its spring, the masses from radius and density)
  [ "$1" = linear ] && material=(--stiffness "$linear_k")
  "$cli" collide --model "$1" --separation force --restitution "$e" "${material[@]}" \
    --radius "$radius" --density "$density" --speed "$speed" --json |
    python3 -c 'import json, sys; print(repr(json.load(sys.stdin)["contact_time"]))'
}

write_data() { # file dt: the pairs' data file (atom_style granular: id type diameter density x y z)
  awk -v n="$pairs" -v s="$side" -v dt="$2" -v v="$speed" -v r="$radius" -v rho="$density" 'BEGIN {
    px = 0.03; pyz = 0.015  # pair pitch along x, and across (> 2R + skin: no neighbours)
    printf "LIGGGHTS data file: %d head-on pairs, bench/liggghts/time_to_solution.sh\n\n", n
    printf "%d atoms\n1 atom types\n\n", 2 * n
    printf "%.17g %.17g xlo xhi\n", -px / 2, (s - 0.5) * px
    printf "%.17g %.17g ylo yhi\n", -pyz / 2, (s - 0.5) * pyz
    printf "%.17g %.17g zlo zhi\n\nAtoms\n\n", -pyz / 2, (s - 0.5) * pyz
    for (p = 1; p <= n; p++) {
      q = p - 1; i = q % s; j = int(q / s) % s; k = int(q / (s * s))
      gap = (3 + (p - 0.5) / n) * v * dt
      printf "%d 1 %.17g %.17g %.17g %.17g %.17g\n", 2 * p - 1, 2 * r, rho, i * px - r - gap / 2, j * pyz, k * pyz
      printf "%d 1 %.17g %.17g %.17g %.17g %.17g\n", 2 * p, 2 * r, rho, i * px + r + gap / 2, j * pyz, k * pyz
    }
    printf "\nVelocities\n\n"
    for (p = 1; p <= n; p++) {
      printf "%d %.17g 0 0 0 0 0\n", 2 * p - 1, v / 2
      printf "%d %.17g 0 0 0 0 0\n", 2 * p, -v / 2
    }
  }' >"$1"
}

table="$dir/tts.dat"
counts="$dir/counts.dat"
checks="$dir/prediction.txt"

run_deck() { # law integration n data dt steps tag [command prefix...]: one run of pairs.in
  local law=$1 integration=$2 n=$3 data=$4 dt=$5 steps=$6 tag=$7
  shift 7
  rm -f "$tag.cpu" "$tag.dump"
  nice -n "$nice_level" "$@" "$exe" -in bench/liggghts/pairs.in \
    -var model "demcontact tangential history $(law_opts "$law" "$integration")" \
    -var data "$data" -var young "$young" -var poisson "$poisson" -var e "$e" -var mu "$mu" \
    -var dt "$dt" -var steps "$steps" -var out "$tag" -echo none -screen none -log "$tag.log" ||
    { echo "run failed, see $tag.log" >&2; exit 1; }
}

dt_of() { awk -v t="$1" -v n="$2" 'BEGIN { printf "%.17g", t / n }'; }
steps_of() { awk -v n="$1" 'BEGIN { print int(4 + 1.5 * n + 10) + 1 }'; }

if [[ " $phases " == *" sweep "* ]]; then
{
  machine ", load at start $(cut -d' ' -f1-3 /proc/loadavg)"
  echo "# $exe -in bench/liggghts/pairs.in, $pairs pairs ($((2 * pairs)) atoms), E $young nu $poisson R $radius rho $density v $speed e $e"
  echo "# law integration N dt steps repeat cpu_s ticks_s loop_wall_s worst mean e_1 e_mid t_c load1"
} >"$table"
: >"$checks"
for law in $laws; do
  tc=$(contact_time "$law")
  echo "# $law: t_c = $tc s" | tee -a "$table"
  for n in $sweep; do
    dt=$(dt_of "$tc" "$n")
    steps=$(steps_of "$n")
    data="$dir/pairs.$law.$n.data"
    write_data "$data" "$dt"
    # repeats alternate the modes, so both see the same minutes of the shared machine
    for rep in $(seq 1 "$repeats"); do
      for integration in point step_average; do
        tag="$dir/$law.$integration.$n"
        load1=$(cut -d' ' -f1 /proc/loadavg)
        run_deck "$law" "$integration" "$n" "$data" "$dt" "$steps" "$tag"
        wall=$(awk '/^Loop time/ { w = $4 } END { print w }' "$tag.log")
        row=$(python3 bench/liggghts/tts.py errors "$tag.dump" "$tag.cpu" "$radius" "$e") ||
          { echo "analysis failed for $tag" >&2; exit 1; }
        # row: cpu_s ticks_s worst mean e_first e_mid
        set -- $row
        printf "%s %s %s %s %s %s %s %s %s %s %s %s %s %s %s\n" "$law" "$integration" "$n" "$dt" "$steps" "$rep" \
          "$1" "$2" "$wall" "$3" "$4" "$5" "$6" "$tc" "$load1" | tee -a "$table"
        rm -f "$tag.dump"
        [ "$rep" = 1 ] || continue
        # the core's prediction for pairs 1 and pairs/2 (their gaps as written)
        g1=$(awk -v n="$pairs" -v dt="$dt" -v v="$speed" 'BEGIN { printf "%.17g", (3 + 0.5 / n) * v * dt }')
        g2=$(awk -v n="$pairs" -v dt="$dt" -v v="$speed" -v p=$((pairs / 2)) 'BEGIN { printf "%.17g", (3 + (p - 0.5) / n) * v * dt }')
        "$predict" "$law" "$integration" "$e" "$young" "$poisson" "$radius" "$density" "$speed" "$dt" "$g1" "$g2" |
          awk -v l="$law" -v i="$integration" -v n="$n" -v h1="$5" -v h2="$6" -v p2=$((pairs / 2)) '
            { c[NR] = $2 } END {
              printf "%s %s t_c/%s pair 1: host %.15f core %.15f rel %.1e; pair %d: host %.15f core %.15f rel %.1e\n",
                l, i, n, h1, c[1], (h1 - c[1]) / c[1], p2, h2, c[2], (h2 - c[2]) / c[2] }' | tee -a "$checks"
      done
    done
    rm -f "$data"
  done
done
echo "# load at end $(cut -d' ' -f1-3 /proc/loadavg)" | tee -a "$table"
fi

# Counts: the instructions of the timed loop (LIGGGHTS's Verlet::run, inclusive)
# under callgrind (instructions only, no cache simulation) at a few of the
# sweep's N, both modes: the cost that does not depend on the machine's load.
if [[ " $phases " == *" count "* ]]; then
  command -v valgrind >/dev/null || { echo "the count phase needs valgrind: apt-get install -y valgrind" >&2; exit 1; }
  {
    machine
    echo "# valgrind --tool=callgrind $exe -in bench/liggghts/pairs.in ..., $pairs pairs: instructions of Verlet::run (inclusive)"
    echo "# law integration N steps instructions"
  } >"$counts"
  for law in $laws; do
    tc=$(contact_time "$law")
    for n in $count_steps; do
      dt=$(dt_of "$tc" "$n")
      steps=$(steps_of "$n")
      data="$dir/pairs.$law.$n.data"
      write_data "$data" "$dt"
      for integration in point step_average; do
        tag="$dir/count.$law.$integration.$n"
        # (stderr: hwloc's note that it cannot read the CPU under valgrind)
        run_deck "$law" "$integration" "$n" "$data" "$dt" "$steps" "$tag" \
          valgrind --tool=callgrind --callgrind-out-file="$tag.out" --log-file="$tag.vg" 2>"$tag.err"
        ir=$(callgrind_annotate --inclusive=yes "$tag.out" | sed 's/([^)]*)//g' |
          awk 'index($0, "Verlet::run") && !done { v = $1; gsub(",", "", v); print v; done = 1 }')
        [ -n "$ir" ] || { echo "no Verlet::run in $tag.out" >&2; exit 1; }
        echo "$law $integration $n $steps $ir" | tee -a "$counts"
        rm -f "$tag.out" "$tag.dump"
      done
      rm -f "$data"
    done
  done
fi

if [[ " $phases " == *" summary "* ]]; then
  python3 bench/liggghts/tts.py summary "$table" "$counts" | tee "$dir/summary.md"
  if command -v gnuplot >/dev/null; then
    python3 bench/liggghts/tts.py plot "$table" "$dir/time_to_solution.svg" >"$dir/plot.gp"
    gnuplot "$dir/plot.gp" && echo "# plot: $dir/time_to_solution.svg"
  fi
fi
