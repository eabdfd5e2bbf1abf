#!/usr/bin/env bash
# The hosts' own shipped examples as a regression suite: each example,
# shortened, with the host's built-in law and with the one-line change to
# demcontact, checking a macroscopic observable against the built-in law's
# within its run-to-run scatter. docs/liggghts.md, "The shipped tutorials".
#
#   bash scripts/host-examples.sh liggghts [--only packing,cohesion] [--table FILE]
#
# Needs the host's build (cargo build --release -p demcontact-liggghts, or set
# DEMCONTACT_LIGGGHTS=path/to/demcontact-liggghts) and its examples package
# (liggghts-doc; scripts/install-deps.sh installs it).
set -euo pipefail
cd "$(dirname "$0")/.."

liggghts() {
    exec python3 tests/examples/liggghts/examples.py "$@"
}

host=${1:-}
[ $# -gt 0 ] && shift
case "$host" in
    liggghts) liggghts "$@" ;;
    *)
        echo "usage: bash scripts/host-examples.sh liggghts [options] (hosts: liggghts)" >&2
        exit 2
        ;;
esac
