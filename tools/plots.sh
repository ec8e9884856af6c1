#!/usr/bin/env bash
# Regenerates the curves of the mechanical examples: runs the decks (tools/lmp, one rank,
# -var images no) into a scratch folder and plots what they write (tools/plot_curves.py) into
# examples/*/pictures/: stress_strain.png (tension), load_deflection.png (beam), load_travel.png
# (brazilian), runout.png (collapse: runout-time of clay, loam and sand).
#   tools/plots.sh [OUTDIR]     (runs and curves in OUTDIR, default a temporary folder)
# About 6 minutes on one core of a 2-core machine, 5 of them the three full collapse runs.
set -eu
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
if [ $# -gt 0 ]; then
  out=$1
  mkdir -p "$out"
else
  out=$(mktemp -d)
  trap 'rm -rf "$out"' EXIT
fi
plot="/usr/bin/python3 $repo/tools/plot_curves.py"

run() {    # run FOLDER DECK [-var ...]: the deck, from its example folder, into $out/FOLDER
  local dir=$out/$1 deck=$2
  shift 2
  mkdir -p "$dir"
  echo "== $deck $* (into $dir)"
  (cd "$(dirname "$repo/$deck")" &&
    timeout 900 "$repo/tools/lmp" -in "$repo/$deck" -log "$dir/log.lammps" -screen none \
      -var images no -var out "$dir" "$@" </dev/null)
  grep -h '^RESULT' "$dir/log.lammps"
}

run tension examples/tension/in.tension
run tension_normal examples/tension/in.tension -var tangential no
$plot tension "$repo/examples/tension/pictures/stress_strain.png" \
  "$out/tension/tension.curve.dat" "$out/tension_normal/tension.curve.dat"
run beam examples/beam/in.beam
$plot beam "$repo/examples/beam/pictures/load_deflection.png" "$out/beam/beam.curve.dat" \
  --modulus "$out/tension/tension.curve.dat"
run brazilian examples/brazilian/in.brazilian
$plot brazilian "$repo/examples/brazilian/pictures/load_travel.png" \
  "$out/brazilian/brazilian.curve.dat"
for material in clay loam sand; do
  run "collapse_$material" examples/collapse/in.collapse -var material "$material"
done
$plot collapse "$repo/examples/collapse/pictures/runout.png" \
  "$out"/collapse_{clay,loam,sand}/collapse.curve.dat
