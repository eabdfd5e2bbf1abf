#!/usr/bin/env bash
# Gets the C++ headers of the installed LAMMPS (Debian's `lammps`), which
# liblammps-dev ships only in part (no pair.h dependencies, no GRANULAR,
# FixNeighHistory or PLUGIN headers), from the Debian source package of
# exactly that version. Uses a private apt configuration with a deb-src line:
# the system's apt sources are not changed. Prints the directory that holds
# the headers (its src/); does nothing when it is already there.
#
#   bash scripts/lammps-headers.sh [dest]      (default: target/lammps-src)
set -euo pipefail
cd "$(dirname "$0")/.."
version=$(dpkg-query -W -f='${Version}' lammps 2>/dev/null) ||
  { echo "lammps is not installed: apt-get install -y lammps liblammps-dev" >&2; exit 1; }
dest=${1:-target/lammps-src}/$version
if [ -f "$dest/src/pair.h" ] && [ -f "$dest/src/fix_neigh_history.h" ] && [ -f "$dest/src/GRANULAR/pair_granular.h" ]; then
  echo "$PWD/$dest/src"; exit 0
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/lists/partial" "$work/archives/partial"
echo "deb-src http://deb.debian.org/debian bookworm main" >"$work/sources.list"
apt_opts=(-o "Dir::Etc::SourceList=$work/sources.list" -o "Dir::Etc::SourceParts=/dev/null"
  -o "Dir::State::Lists=$work/lists" -o "Dir::Cache::Archives=$work/archives" -qq)
apt-get "${apt_opts[@]}" update >&2
( cd "$work" && apt-get "${apt_opts[@]}" source --download-only "lammps=$version" >&2 )
orig=$(ls "$work"/lammps_*.orig.tar.* | head -1)
mkdir -p "$dest"
# only the headers (and the few sources a shim compiles out of tree)
tar -xf "$orig" -C "$dest" --strip-components=1 --wildcards --no-wildcards-match-slash \
  '*/src/*.h' '*/src/GRANULAR/*' '*/src/PLUGIN/*' '*/src/fmt/*'
# the shipped API headers must be these very files
for h in /usr/include/lammps/*.h; do
  cmp -s "$h" "$dest/src/$(basename "$h")" ||
    { echo "$(basename "$h") differs from the installed header: not the installed version" >&2; exit 1; }
done
echo "$PWD/$dest/src"
