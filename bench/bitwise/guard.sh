#!/usr/bin/env bash
# The guard of a behaviour-preserving change: the same inputs through two builds must give the
# same numbers, bit for bit. It runs, with the build in PLANEDEM_BUILD (default build/):
#   - the scenes of bench/bitwise/scene.lmp (unbonded and bonded packings) with every feature
#     set of bench/compare.py, 1000 steps, thermo to 17 digits;
#   - the example decks that have reference logs, on one rank;
#   - the core's fuzz driver (its digest of every result and state);
# and writes their outputs, without timings, into OUTDIR.
#   bench/bitwise/guard.sh run OUTDIR [--quick]   # --quick: 200 steps, 10^6 fuzz evaluations
#   bench/bitwise/guard.sh compare OLD NEW        # lists every output that differs
set -euo pipefail
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
build=${PLANEDEM_BUILD:-$repo/build}
export PLANEDEM_BUILD=$build OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1

# the lines of a log that depend on the machine, the time or the build, not on the numbers
strip_log() {
  grep -v -E '^(LAMMPS \(|OMP_NUM_THREADS|  using |Loop time|Performance:|[0-9.]+% CPU use|Total wall time|Per MPI rank memory|Section +\||[A-Z][a-z]+ +\||Nlocal:|Nghost:|Neighs:|FullNghs:|Total # of neighbors|Ave neighs|Neighbor list builds|Dangerous builds|  read_data CPU|  create_atoms CPU|  reading |  special bonds CPU|Loaded [0-9]+ plugins|Loading plugin|  (author|compiled|version))' |
    grep -v -E 'of the loop time|CPU = |MPI task timing|^----|%varavg|^ *$' |
    sed -E 's/ \(src\/[^)]*:[0-9]+\)$//' || true
}

run_all() {
  local out=$1 steps=1000 evals=10000000
  [ "${2:-}" = --quick ] && steps=200 evals=1000000
  mkdir -p "$out"
  local plane="pair_style gran/plane/history"
  local variants=(
    "all|$plane|pair_coeff 1 1 1e10 5e9 0.1 0.1 0.5 CT"
    "damping_no|$plane damping no|pair_coeff 1 1 1e10 5e9 0 0 0.5 CT"
    "tangential_no|$plane tangential no|pair_coeff 1 1 1e10 0 0.1 0.1 0.5 CT"
    "cohesion_no|$plane cohesion no|pair_coeff 1 1 1e10 5e9 0.1 0.1 0.5 0"
    "slip_elastic|$plane slip elastic|pair_coeff 1 1 1e10 5e9 0.1 0.1 0.5 CT"
    "all_off|$plane damping no cohesion no tangential no|pair_coeff 1 1 1e10 0 0 0 0 0"
    "damage_rolling_no|$plane damage yes rolling no|pair_coeff 1 1 1e10 5e9 0.1 0.1 0.5 CT"
    "modulus|$plane|pair_coeff 1 1 modulus 2e8 2 0.1 0.1 0.5 CT"
    "off_by_keyword|$plane damping no|pair_coeff 1 1 1e10 5e9 0.1 0.1 0.5 CT"
  )
  local scene a ct v name pair coeff
  for scene in unbonded bonded; do
    if [ $scene = unbonded ]; then a=0.0199 ct=0; else a=0.019998 ct="1e5 tension 2e6"; fi
    for v in "${variants[@]}"; do
      IFS='|' read -r name pair coeff <<<"$v"
      coeff=${coeff//CT/$ct}
      "$repo/tools/lmp" -in "$repo/bench/bitwise/scene.lmp" -screen none \
        -var a $a -var steps $steps -var pair "$pair" -var coeff "$coeff" \
        -echo none -nocite -log "$out/scene.$scene.$name.log" >/dev/null 2>&1 ||
        echo "FAILED: scene $scene $name" >>"$out/failures"
      strip_log <"$out/scene.$scene.$name.log" >"$out/scene.$scene.$name.txt"
      rm -f "$out/scene.$scene.$name.log"
    done
  done
  # the example decks with reference logs, as CTest runs them, one rank
  local deck tmp extra
  tmp=$(mktemp -d)
  for deck in beam/in.beam tension/in.tension brazilian/in.brazilian collision/in.collision \
    collision/in.threshold collapse/in.collapse; do
    name=$(echo "$deck" | tr '/' '.')
    extra=()    # the collapse as CTest shortens it
    [ "$deck" = collapse/in.collapse ] && extra=(-var W 0.06 -var H 0.12 -var tflow 0.2)
    (cd "$repo/examples/$(dirname "$deck")" &&
      timeout 900 "$repo/tools/lmp" -in "$(basename "$deck")" -screen none -log "$tmp/$name.log" \
        -var out "$tmp" -var images no "${extra[@]}" >/dev/null 2>&1) ||
      echo "FAILED: $deck" >>"$out/failures"
    strip_log <"$tmp/$name.log" | sed "s|$tmp|OUT|g" >"$out/example.$name.txt"
  done
  rm -rf "$tmp"
  "$build/unittest/fuzz_contact" --evaluations $evals --seed 7 >"$out/fuzz.txt" 2>&1 ||
    echo "FAILED: fuzz" >>"$out/failures"
  echo "guard outputs in $out"
}

compare() {
  local old=$1 new=$2 f differ=0 same=0
  for f in "$old"/*.txt; do
    if cmp -s "$f" "$new/$(basename "$f")"; then
      same=$((same + 1))
    else
      differ=$((differ + 1))
      echo "DIFFERS: $(basename "$f")"
      diff "$f" "$new/$(basename "$f")" | head -6
    fi
  done
  [ -f "$new/failures" ] && cat "$new/failures"
  echo "$same identical, $differ differ"
  [ $differ = 0 ]
}

case "${1:-}" in
  run) shift; run_all "$@" ;;
  compare) shift; compare "$@" ;;
  *) sed -n '2,12p' "$0"; exit 2 ;;
esac
