#!/usr/bin/env bash
# Fresh-machine set-up for planedem: Debian packages, the LAMMPS source (Debian's orig
# tarball, checksum-verified), a cached LAMMPS build, and the plugin build in ./build.
#
#   tools/setup.sh            # everything; prints the paths it made
#   PLANEDEM_CACHE=dir        # where LAMMPS is cached (default ~/.cache/planedem)
#   PLANEDEM_WITH_KSPACE=1    # also build KSPACE with FFTW3 (a separate cache entry)
#   PLANEDEM_WITH_INTREE=1    # also build the in-tree LAMMPS (planedem compiled in, no plugin;
#                             # tools/intree.sh, cached; tools/test.sh sets it)
#   PLANEDEM_JOBS=N           # parallel build jobs (default: nproc)
set -euo pipefail

repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
conf="$repo/cmake/lammps.conf"
cache=${PLANEDEM_CACHE:-$HOME/.cache/planedem}
jobs=${PLANEDEM_JOBS:-$(nproc)}
kspace=${PLANEDEM_WITH_KSPACE:-0}

log() { printf '[setup] %s\n' "$*" >&2; }
die() { printf '[setup] ERROR: %s\n' "$*" >&2; exit 1; }

# KEY=VALUE lines of cmake/lammps.conf become shell variables.
while IFS='=' read -r key value; do
  case "$key" in '' | \#*) continue ;; esac
  printf -v "$key" '%s' "$value"
done <"$conf"

# ---------------------------------------------------------------- Debian packages
packages=(build-essential cmake openmpi-bin libopenmpi-dev libpng-dev libjpeg-dev zlib1g-dev
  libgtest-dev xz-utils curl ca-certificates python3 python3-numpy python3-ase python3-matplotlib)
[ "$kspace" = 1 ] && packages+=(libfftw3-dev)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  log "installing: ${missing[*]}"
  [ "$(id -u)" = 0 ] || die "need root to apt-get install ${missing[*]}"
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

# ---------------------------------------------------------------- LAMMPS source
srcroot="$cache/src"
srcdir="$srcroot/lammps-$LAMMPS_VERSION_NAME"
tarball="$cache/$LAMMPS_ORIG_TARBALL"

# The mirror the machine's apt already uses for Debian itself (never hard-coded here).
debian_mirror() {
  local f uri
  for f in /etc/apt/sources.list.d/*.sources; do
    [ -f "$f" ] || continue
    # deb822 stanzas: the URIs of a stanza whose Suites name a plain Debian suite.
    uri=$(awk 'BEGIN{RS=""} /Suites:[^\n]*(bookworm|trixie|stable)( |\n|$)/ && !/security/ {
            if (match($0, /URIs:[ \t]*[^ \t\n]+/)) { s=substr($0,RSTART,RLENGTH); sub(/URIs:[ \t]*/,"",s); print s; exit } }' "$f")
    [ -n "$uri" ] && { echo "$uri"; return; }
  done
  for f in /etc/apt/sources.list /etc/apt/sources.list.d/*.list; do
    [ -f "$f" ] || continue
    uri=$(awk '$1=="deb" && $0 !~ /security/ { for (i=2;i<=NF;i++) if ($i ~ /^[a-z]+:\/\//) { print $i; exit } }' "$f")
    [ -n "$uri" ] && { echo "$uri"; return; }
  done
}

fetch_source() {
  local mirror aptdir uri line
  mirror=$(debian_mirror)
  [ -n "$mirror" ] || die "could not read a Debian mirror from the apt configuration"
  aptdir="$cache/apt"
  mkdir -p "$aptdir/lists/partial" "$aptdir/archives/partial"
  echo "deb-src $mirror $LAMMPS_DEB_SUITE main" >"$aptdir/sources.list"
  local aptopts=(-o "Dir::Etc::SourceList=$aptdir/sources.list" -o "Dir::Etc::SourceParts=/dev/null"
    -o "Dir::State::Lists=$aptdir/lists" -o "Dir::Cache=$aptdir" -o "APT::Sandbox::User=root")
  log "reading $LAMMPS_DEB_SUITE sources index (private apt configuration in $aptdir)"
  apt-get "${aptopts[@]}" update -qq
  line=$( (cd "$aptdir" && apt-get "${aptopts[@]}" source --print-uris "$LAMMPS_DEB_PACKAGE") |
    grep -F "$LAMMPS_ORIG_TARBALL" | head -1)
  [ -n "$line" ] || die "apt lists no $LAMMPS_ORIG_TARBALL for $LAMMPS_DEB_PACKAGE in $LAMMPS_DEB_SUITE"
  uri=$(echo "$line" | awk '{print $1}' | tr -d "'")
  echo "$line" | grep -qi "SHA256:$LAMMPS_ORIG_SHA256" ||
    die "apt's checksum for $LAMMPS_ORIG_TARBALL differs from cmake/lammps.conf: $line"
  log "downloading $LAMMPS_ORIG_TARBALL"
  curl -fsSL --retry 3 -o "$tarball.part" "$uri"
  mv "$tarball.part" "$tarball"
}

if [ ! -f "$srcdir/.planedem-extracted" ]; then
  mkdir -p "$cache"
  if [ ! -f "$tarball" ] || ! echo "$LAMMPS_ORIG_SHA256  $tarball" | sha256sum -c --status; then
    fetch_source
  fi
  echo "$LAMMPS_ORIG_SHA256  $tarball" | sha256sum -c --status ||
    die "sha256 of $tarball is not $LAMMPS_ORIG_SHA256"
  log "checksum ok; extracting"
  rm -rf "$srcdir" "$srcroot/extract"
  mkdir -p "$srcroot/extract"
  tar -xf "$tarball" -C "$srcroot/extract"
  top=$(find "$srcroot/extract" -mindepth 1 -maxdepth 1 -type d | head -1)
  [ -f "$top/src/lammps.h" ] || die "unexpected tarball layout (no src/lammps.h)"
  mv "$top" "$srcdir"
  rm -rf "$srcroot/extract"
  touch "$srcdir/.planedem-extracted"
fi

# ---------------------------------------------------------------- LAMMPS build (cached)
pkgopts=()
for p in $LAMMPS_PACKAGES; do pkgopts+=("-DPKG_$p=on"); done
if [ "$kspace" = 1 ]; then pkgopts+=(-DPKG_KSPACE=on -DFFT=FFTW3); fi
# shellcheck disable=SC2206
cmakeopts=($LAMMPS_CMAKE_OPTIONS "${pkgopts[@]}")
key=$(printf '%s\n' "$LAMMPS_ORIG_SHA256" "${cmakeopts[@]}" "$(mpicxx --showme:version 2>&1)" |
  sha256sum | cut -c1-12)
lmpbuild="$cache/build-$LAMMPS_VERSION_NAME-$key"
if [ ! -f "$lmpbuild/.planedem-built" ]; then
  log "building LAMMPS $LAMMPS_VERSION_NAME (${cmakeopts[*]}) in $lmpbuild, $jobs jobs"
  cmake -S "$srcdir/cmake" -B "$lmpbuild" -DCMAKE_CXX_COMPILER=mpicxx -DCMAKE_C_COMPILER=mpicc \
    "${cmakeopts[@]}" >"$lmpbuild.configure.log" 2>&1 ||
    { tail -30 "$lmpbuild.configure.log"; die "LAMMPS configure failed"; }
  cmake --build "$lmpbuild" -j "$jobs" >"$lmpbuild.build.log" 2>&1 ||
    { tail -30 "$lmpbuild.build.log"; die "LAMMPS build failed"; }
  printf '%s\n' "${cmakeopts[@]}" >"$lmpbuild/.planedem-built"
fi
# the binary must be the version we built and must load the liblammps next to it (RPATH)
lmphelp=$("$lmpbuild/lmp" -h)
grep -q "Simulator - $LAMMPS_VERSION_STRING" <<<"$lmphelp" ||
  die "$lmpbuild/lmp does not report LAMMPS $LAMMPS_VERSION_STRING"
for p in $LAMMPS_PACKAGES; do
  grep -A2 "^Installed packages:" <<<"$lmphelp" | grep -qw -- "$p" || die "$lmpbuild/lmp lacks package $p"
done
lmplibs=$(ldd "$lmpbuild/lmp")    # (not piped into grep -q: SIGPIPE under pipefail)
grep -q "$lmpbuild/liblammps" <<<"$lmplibs" || die "$lmpbuild/lmp does not load its own liblammps"

# ---------------------------------------------------------------- planedem build
build="${PLANEDEM_BUILD:-$repo/build}"
cmake -S "$repo" -B "$build" -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=mpicxx \
  -DLAMMPS_SOURCE_DIR="$srcdir/src" -DLAMMPS_BINARY_DIR="$lmpbuild" >"$build.configure.log" 2>&1 ||
  { tail -30 "$build.configure.log"; die "planedem configure failed"; }
cmake --build "$build" -j "$jobs" >"$build.build.log" 2>&1 ||
  { grep -E -A3 'error' "$build.build.log" | head -40; die "planedem build failed (see $build.build.log)"; }
grep -E 'warning' "$build.build.log" >&2 || true
[ -f "$build/planedemplugin.so" ] || die "planedem build made no planedemplugin.so"
# where tools/lmp and the tests find LAMMPS
cat >"$build/planedem.env" <<ENV
PLANEDEM_LMP=$lmpbuild/lmp
PLANEDEM_LAMMPS_BUILD=$lmpbuild
PLANEDEM_LAMMPS_SRC=$srcdir
PLANEDEM_PLUGIN=$build/planedemplugin.so
ENV

log "LAMMPS source : $srcdir"
log "LAMMPS build  : $lmpbuild"
log "plugin        : $build/planedemplugin.so"

# ---------------------------------------------------------------- in-tree build (optional)
if [ "${PLANEDEM_WITH_INTREE:-0}" = 1 ]; then
  PLANEDEM_CACHE="$cache" PLANEDEM_JOBS="$jobs" PLANEDEM_BUILD="$build" bash "$repo/tools/intree.sh"
fi
