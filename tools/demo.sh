#!/usr/bin/env bash
# Demo: set up everything on a fresh machine (tools/setup.sh), then run the default example
# deck (two discs that collide and bond) and say where its outputs are.
#   tools/demo.sh [example-name]      (default: collision)
set -euo pipefail
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
example=${1:-collision}
bash "$repo/tools/setup.sh"
deck_dir="$repo/examples/$example"
[ -d "$deck_dir" ] || { echo "demo: no example $example in examples/" >&2; exit 1; }
out="$repo/build/examples/$example"
mkdir -p "$out"
cd "$out"
echo "[demo] running examples/$example in $out"
timeout 600 "$repo/tools/lmp" -in "$deck_dir/in.$example" -log "$out/log.lammps" -var out "$out" \
  | grep -E '^(RESULT|CHECK|WARNING|ERROR)' || true
[ "${PIPESTATUS[0]}" = 0 ] || { echo "[demo] the deck failed: see $out/log.lammps" >&2; exit 1; }
echo "[demo] outputs:"
ls -1 "$out" | sed "s|^|[demo]   $out/|"
