#!/usr/bin/env bash
# The whole test suite: formatting, lints, the core (with the header check),
# then each host plugin against the real host. Called by .ci/run.
set -euo pipefail
cd "$(dirname "$0")/.."

bash scripts/install-deps.sh

echo "== format and lints"
cargo fmt --all -- --check
cargo clippy --all-targets --features header-check -- -D warnings

echo "== core, C ABI, C/C++ examples, CLI"
cargo test --release --features header-check

echo "== the README's main job, as the README gives it"
report_dir=$(mktemp -d)
cargo run --release -- report --out "$report_dir/report"
test -s "$report_dir/report/report.md"
rm -rf "$report_dir"

# clippy and a host's tests (tests/HOST_*.rs) against the real host, in its
# own target directory
host_checks() { # host target-dir
  cargo clippy --all-targets --features "$1" --target-dir "$2" -- -D warnings
  cargo test --release --features "$1" --target-dir "$2" $(for t in tests/"$1"_*.rs; do echo --test "$(basename "$t" .rs)"; done)
}

for host in liggghts yade; do
  if grep -q "^$host = " Cargo.toml && ls tests/${host}_*.rs >/dev/null 2>&1; then
    echo "== $host plugin against the real $host"
    host_checks "$host" "target/$host"
  fi
done

if grep -q "^liggghts = " Cargo.toml; then
  # docs/liggghts.md, Build: the shim as clang bitcode, the core inlined into it
  echo "== liggghts plugin, cross-language LTO build"
  RUSTFLAGS=-Clinker-plugin-lto host_checks liggghts target/liggghts-lto
fi
