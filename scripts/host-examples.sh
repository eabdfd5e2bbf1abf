#!/usr/bin/env bash
# The hosts' own shipped examples as a regression suite: each
# example, modified at run time from the installed file with the smallest
# change a user makes (the contact law's names) and shortened, runs with the
# host's built-in law and with demcontact, and a macroscopic observable of
# the two runs is compared with the built-in law's within a stated tolerance
# (docs/liggghts.md, "The shipped tutorials"; docs/yade.md, "The shipped
# examples").
#
#   bash scripts/host-examples.sh liggghts [--only packing,cohesion] [--table FILE]
#   bash scripts/host-examples.sh yade [--only case1,case3,...] [--table docs/yade.md] [--scatter]
#   bash scripts/host-examples.sh lammps [--only pour,box,...] [--controls 4] [--jobs 2] [--table docs/lammps.md]
#
# liggghts: tests/examples/liggghts/examples.py; needs the host's build
# (cargo build --release -p demcontact-liggghts, or set
# DEMCONTACT_LIGGGHTS=path/to/demcontact-liggghts) and its examples package
# (liggghts-doc; scripts/install-deps.sh installs it).
# yade: tests/examples/yade/run.py (results in target/host-examples/yade); its
# build as above, or DEMCONTACT_YADE=path/to/demcontact-yade.
# lammps: tests/examples/lammps/run.py (results in target/host-examples/lammps);
# every granular deck of Debian's lammps-examples, with LAMMPS's own law run
# with several seeds as the control; the build of
# cargo build --release -p demcontact-lammps --target-dir target/hosts, or
# DEMCONTACT_LAMMPS=path/to/demcontact-lammps.
# The test suite runs a short subset of each (tests/liggghts_examples.rs,
# tests/yade_examples.rs, tests/lammps_examples.rs).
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
    lammps)
        launcher=${DEMCONTACT_LAMMPS:-}
        if [ -z "$launcher" ]; then
            cargo build --release -p demcontact-lammps --target-dir target/hosts
            launcher=target/hosts/release/demcontact-lammps
        fi
        exec python3 tests/examples/lammps/run.py --launcher "$launcher" \
            --json target/host-examples/lammps/results.json "$@"
        ;;
    *)
        echo "usage: bash scripts/host-examples.sh liggghts|yade|lammps [options] (liggghts: of tests/examples/liggghts/examples.py; yade: of tests/examples/yade/run.py; lammps: of tests/examples/lammps/run.py)" >&2
        exit 2
        ;;
esac
