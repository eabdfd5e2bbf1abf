# Shared by run.sh and count.sh (sourced from the project root): the launcher
# of the build under test, the results directory, and bench/common.sh (the
# machine line, the callgrind protocol).
target=${CARGO_TARGET_DIR:-target}
exe="$target/release/demcontact-liggghts"
[ -x "$exe" ] || { echo "build first: cargo build --release -p demcontact-liggghts (or set CARGO_TARGET_DIR)" >&2; exit 1; }
out=${BENCH_OUT:-bench/liggghts/results}
mkdir -p "$out"
. bench/common.sh
