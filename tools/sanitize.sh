#!/usr/bin/env bash
# AddressSanitizer and UndefinedBehaviorSanitizer over the core tests, the fuzz driver, the
# LAMMPS tests (their executable carries the sanitizer runtime, so the plugin it loads is
# checked) and three example decks run by the project's LAMMPS with the sanitized plugin
# (the runtime preloaded). Builds in build-sanitize/; run tools/setup.sh first.
#   tools/sanitize.sh
set -euo pipefail
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
env_file="${PLANEDEM_BUILD:-$repo/build}/planedem.env"
[ -f "$env_file" ] || { echo "tools/sanitize.sh: run tools/setup.sh first" >&2; exit 1; }
# shellcheck disable=SC1090
. "$env_file"
out="$repo/build-sanitize"
flags="-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined"
cmake -S "$repo" -B "$out" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS="$flags" \
  -DLAMMPS_SOURCE_DIR="$PLANEDEM_LAMMPS_SRC/src" -DLAMMPS_BINARY_DIR="$PLANEDEM_LAMMPS_BUILD" \
  >"$out.configure.log"
# LAMMPS and MPI keep memory to the end of the process: leaks are not ours to report (also
# while the build lists the tests of the sanitized executables)
export ASAN_OPTIONS=detect_leaks=0:abort_on_error=1
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
cmake --build "$out" -j "$(nproc)" >"$out.build.log"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
echo "[sanitize] core tests, fuzz driver, LAMMPS tests"
for t in "$out"/unittest/test_*; do    # the core tests, one per header of src/core
  case "$t" in *.cmake) continue ;; esac
  [ -x "$t" ] && "$t" --gtest_brief=1
done
"$out/unittest/fuzz_contact" --evaluations 200000 --seed 1 | tail -1
"$out/unittest/lammps/test_pair_lammps" --gtest_brief=1
echo "[sanitize] example decks through LAMMPS with the sanitized plugin"
preload="$(gcc -print-file-name=libasan.so):$(gcc -print-file-name=libubsan.so)"
work=$(mktemp -d)
run_deck() {
  (cd "$work" && LD_PRELOAD="$preload" LAMMPS_PLUGIN_PATH="$out" \
    LAMMPS_POTENTIALS="$repo/potentials" PLANEDEM_ROOT="$repo" \
    timeout 600 "$PLANEDEM_LMP" -log none -screen none -nocite -in "$@") && echo "  ok: $*"
}
run_deck "$repo/examples/collision/in.collision"
run_deck "$repo/examples/tension/in.tension" -var tangential no
run_deck "$repo/unittest/lammps/cluster.lmp" -var out "$work"
rm -rf "$work"
echo "[sanitize] clean"
