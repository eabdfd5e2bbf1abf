#!/usr/bin/env bash
# The hosts' own shipped examples as a regression suite (issue 14): each
# example, modified at run time from the installed file with the smallest
# change a user makes (the contact law's names) and shortened, runs with the
# host's built-in law and with demcontact, and a macroscopic observable of
# the two runs is compared with the built-in law's within a stated tolerance
# (docs/liggghts.md, "The shipped tutorials"; docs/yade.md, "The shipped
# examples").
#
#   bash scripts/host-examples.sh liggghts [--only packing,cohesion] [--table FILE]
#   bash scripts/host-examples.sh yade [--only case1,case3,...] [--table docs/yade.md] [--scatter]
#
# liggghts: tests/examples/liggghts/examples.py; needs the host's build
# (cargo build --release -p demcontact-liggghts, or set
# DEMCONTACT_LIGGGHTS=path/to/demcontact-liggghts) and its examples package
# (liggghts-doc; scripts/install-deps.sh installs it).
# yade: tests/examples/yade/run.py (results in target/host-examples/yade); its
# build as above, or DEMCONTACT_YADE=path/to/demcontact-yade.
# The test suite runs a short subset of each (tests/liggghts_examples.rs,
# tests/yade_examples.rs).
set -euo pipefail
cd "$(dirname "$0")/.."

host=${1:-}
[ $# -gt 0 ] && shift
case "$host" in
    liggghts)
        exec python3 tests/examples/liggghts/examples.py "$@"
        ;;
    yade)
        launcher=${DEMCONTACT_YADE:-}
        if [ -z "$launcher" ]; then
            cargo build --release -p demcontact-yade
            launcher=${CARGO_TARGET_DIR:-target}/release/demcontact-yade
        fi
        python3 tests/examples/yade/run.py "$launcher" target/host-examples/yade \
            --json target/host-examples/yade/results.json "$@"
        ;;
    *)
        echo "usage: bash scripts/host-examples.sh liggghts|yade [options] (liggghts: of tests/examples/liggghts/examples.py; yade: of tests/examples/yade/run.py)" >&2
        exit 2
        ;;
esac
