#!/usr/bin/env bash
# The in-tree LAMMPS build: planedem compiled into LAMMPS by tools/install-into-lammps.sh, the
# way a site without the PLUGIN package builds it; static, MPI, GRANULAR, no PLUGIN. It lives in
# ~/.cache/planedem/intree-<version>-<key>/ (a copy of the LAMMPS source, never the plugin
# build's tree, and its build), keyed like the plugin's LAMMPS build and by this checkout.
# The first build compiles LAMMPS (about 10 minutes on 2 cores); later runs copy only changed
# planedem files and recompile only what depends on them. Writes build/planedem-intree.env,
# which `tools/lmp --intree` reads. Run tools/setup.sh first (PLANEDEM_WITH_INTREE=1 calls this).
#   tools/intree.sh              # build or update
#   tools/intree.sh --if-built   # update an existing build; exit 77 (CTest: skipped) without one
set -euo pipefail
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
conf="$repo/cmake/lammps.conf"
cache=${PLANEDEM_CACHE:-$HOME/.cache/planedem}
jobs=${PLANEDEM_JOBS:-$(nproc)}
build="${PLANEDEM_BUILD:-$repo/build}"
log() { printf '[intree] %s\n' "$*" >&2; }
die() { printf '[intree] ERROR: %s\n' "$*" >&2; exit 1; }

while IFS='=' read -r key value; do
  case "$key" in '' | \#*) continue ;; esac
  printf -v "$key" '%s' "$value"
done <"$conf"

# the plugin build's options, but static and without PLUGIN; GRANULAR for the decks that use
# fix wall/gran or pair granular (collapse, repose)
opts=()
for o in $LAMMPS_CMAKE_OPTIONS; do
  case "$o" in -DBUILD_SHARED_LIBS=*) ;; *) opts+=("$o") ;; esac
done
opts+=(-DBUILD_SHARED_LIBS=off -DPKG_GRANULAR=on -DPKG_PLUGIN=off)
key=$(printf '%s\n' "$LAMMPS_ORIG_SHA256" "${opts[@]}" "$(mpicxx --showme:version 2>&1)" "$repo" |
  sha256sum | cut -c1-12)
top="$cache/intree-$LAMMPS_VERSION_NAME-$key"
tree="$top/lammps"
lmpbuild="$top/build"

if [ "${1:-}" = --if-built ] && [ ! -f "$lmpbuild/.planedem-built" ]; then
  echo "[intree] no in-tree LAMMPS build for $repo yet: run PLANEDEM_WITH_INTREE=1 tools/setup.sh (tools/test.sh does)"
  exit 77
fi

srcdir="$cache/src/lammps-$LAMMPS_VERSION_NAME"
[ -f "$srcdir/.planedem-extracted" ] || die "no LAMMPS source in $srcdir: run tools/setup.sh first"
mkdir -p "$top"
exec 9>"$top/lock"
flock 9    # one build at a time in this folder

# a copy of the LAMMPS source: src/, cmake/ and lib/ copied (the install writes into src/), the
# rest linked to the extracted tree, which stays as it is
if [ ! -f "$tree/.planedem-copied" ]; then
  log "copying the LAMMPS source into $tree"
  rm -rf "$tree"
  mkdir -p "$tree"
  for d in "$srcdir"/*; do
    case "$(basename "$d")" in
      src | cmake | lib) cp -a "$d" "$tree/" ;;
      *) ln -s "$d" "$tree/$(basename "$d")" ;;
    esac
  done
  touch "$tree/.planedem-copied"
fi

bash "$repo/tools/install-into-lammps.sh" "$tree" >&2

if [ ! -f "$lmpbuild/.planedem-configured" ]; then
  log "configuring LAMMPS $LAMMPS_VERSION_NAME (${opts[*]}) in $lmpbuild"
  cmake -S "$tree/cmake" -B "$lmpbuild" -DCMAKE_CXX_COMPILER=mpicxx -DCMAKE_C_COMPILER=mpicc \
    "${opts[@]}" >"$top/configure.log" 2>&1 ||
    { tail -30 "$top/configure.log"; die "in-tree LAMMPS configure failed (see $top/configure.log)"; }
  printf '%s\n' "${opts[@]}" >"$lmpbuild/.planedem-configured"
fi
log "building $lmpbuild/lmp, $jobs jobs"
cmake --build "$lmpbuild" -j "$jobs" >"$top/build.log" 2>&1 ||
  { grep -E -A3 'error' "$top/build.log" | head -40; die "in-tree LAMMPS build failed (see $top/build.log)"; }
log "compiled $(grep -c 'Building CXX' "$top/build.log" || true) files"

# the style is compiled in, the PLUGIN package is not, and lmp is linked statically to LAMMPS
lmp="$lmpbuild/lmp"
lmphelp=$("$lmp" -h)
grep -q "Simulator - $LAMMPS_VERSION_STRING" <<<"$lmphelp" ||
  die "$lmp does not report LAMMPS $LAMMPS_VERSION_STRING"
packages=$(grep -A2 "^Installed packages:" <<<"$lmphelp")
grep -qw GRANULAR <<<"$packages" || die "$lmp lacks package GRANULAR"
! grep -qw PLUGIN <<<"$packages" || die "$lmp has the PLUGIN package: it is no in-tree test"
pairs=$(sed -n '/^\* Pair styles:/,/^\* /p' <<<"$lmphelp")
grep -qw 'gran/plane/history' <<<"$pairs" || die "$lmp does not list pair style gran/plane/history"
lmplibs=$(ldd "$lmp")
! grep -q liblammps <<<"$lmplibs" || die "$lmp loads a shared liblammps"

mkdir -p "$build"
cat >"$build/planedem-intree.env" <<ENV
PLANEDEM_INTREE_LMP=$lmp
PLANEDEM_INTREE_LAMMPS=$tree
ENV
touch "$lmpbuild/.planedem-built"
log "in-tree LAMMPS: $lmp"
