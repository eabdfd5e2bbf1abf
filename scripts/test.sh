#!/usr/bin/env bash
# The whole test suite: formatting, lints, the core (with the header check),
# then the host plugins against the real hosts, from one build with every
# host plugin (the workspace members liggghts-plugin/, yade-plugin/ and
# lammps-plugin/).
# Called by .ci/run.
set -euo pipefail
cd "$(dirname "$0")/.."

bash scripts/install-deps.sh

echo "== format and lints"
cargo fmt --all -- --check
cargo clippy --all-targets --features demcontact/header-check -- -D warnings

echo "== core, C ABI, C/C++ examples; the analysis; the CLI (the default members)"
cargo test --release --features demcontact/header-check

echo "== the README's main job, as the README gives it"
report_dir=$(mktemp -d)
cargo run --release -- report --out "$report_dir/report"
test -s "$report_dir/report/report.md"
rm -rf "$report_dir"

# The host plugin packages (tests/HOST_*.rs are their test targets).
plugins=()
for host in liggghts yade lammps; do
  if grep -q "\"$host-plugin\"" Cargo.toml && [ -f "$host-plugin/Cargo.toml" ]; then
    plugins+=(-p "demcontact-$host")
  fi
done

if [ ${#plugins[@]} -gt 0 ]; then
  echo "== host plugins: lints, one build with every host, their tests against the real hosts"
  cargo clippy "${plugins[@]}" --all-targets --target-dir target/hosts -- -D warnings
  # every host test runs against one build of all these packages (the
  # plugin libraries, the launchers and the core they link), made by the
  # tests with the same package selection (tests/hosts/workspace.rs)
  cargo test --release "${plugins[@]}" --target-dir target/hosts
fi

if [ -f liggghts-plugin/Cargo.toml ]; then
  # docs/liggghts.md, Build: the shim as clang bitcode, the core inlined into it
  echo "== liggghts plugin, cross-language LTO build"
  export RUSTFLAGS=-Clinker-plugin-lto
  cargo clippy -p demcontact-liggghts --all-targets --target-dir target/liggghts-lto -- -D warnings
  cargo test --release -p demcontact-liggghts --target-dir target/liggghts-lto
  unset RUSTFLAGS
fi
