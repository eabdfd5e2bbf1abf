#!/usr/bin/env bash
# The hosts' own shipped examples as a regression suite (issue 14): each
# example, modified at run time from the installed file with the smallest
# change a user makes (the contact law's names) and shortened, runs with the
# host's built-in law and with demcontact, and a macroscopic observable of
# the two runs is compared within a stated tolerance.
#
#   bash scripts/host-examples.sh yade [--only case1,case3,...] [--table docs/yade.md] [--scatter]
#
# yade: tests/examples/yade/run.py (the examples and their checks; results
# in target/host-examples/yade). The test suite runs a short subset
# (tests/yade_examples.rs).
set -euo pipefail
cd "$(dirname "$0")/.."

host=${1:-}
[ $# -gt 0 ] && shift
case "$host" in
  yade)
    cargo build --release -p demcontact-yade
    python3 tests/examples/yade/run.py target/release/demcontact-yade target/host-examples/yade \
      --json target/host-examples/yade/results.json "$@"
    ;;
  *)
    echo "usage: bash scripts/host-examples.sh yade [options of tests/examples/yade/run.py]" >&2
    exit 2
    ;;
esac
