#!/usr/bin/env bash
# The angle of repose of the same pour under four contact laws and three seeds, two runs at a
# time: gran/plane/history with and without its rolling moment, pair granular with and
# without rolling sds. Prints one RESULT line per run (angle.py), then the mean and spread.
#   examples/repose/compare.sh [OUTDIR] [n]        (about 10 minutes on 2 cores with n = 600)
set -eu
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
out=${1:-$(mktemp -d)}
n=${2:-600}
mkdir -p "$out"
runs=""
for seed in 4928 5928 6928; do
  for law in "plane yes" "plane no" "granular yes" "granular no"; do
    runs+="$law $seed"$'\n'
  done
done
run_one() {
  local law=$1 rolling=$2 seed=$3 dir="$out/$1.$2.$3"
  mkdir -p "$dir"
  timeout 1500 "$repo/tools/lmp" -in "$repo/examples/repose/in.repose" -var law "$law" \
    -var rolling "$rolling" -var seed "$seed" -var n "$n" -var out "$dir" -var images no \
    -log "$dir/log.lammps" -screen none </dev/null
  python3 "$repo/examples/repose/angle.py" "$dir/repose.final.dump" "$law rolling $rolling seed $seed" \
    >"$dir/result"
}
while read -r a b c && read -r d e f; do
  run_one "$a" "$b" "$c" &
  run_one "$d" "$e" "$f" &
  wait
done <<<"$runs"
cat "$out"/*/result | sort
python3 - "$out" <<'PY'
import glob, re, statistics, sys
groups = {}
for path in glob.glob(sys.argv[1] + "/*/result"):
    m = re.search(r"RESULT repose (\w+ rolling \w+) seed \d+: \d+ discs, height ([\d.]+) m, .* mean ([\d.]+) degrees",
                  open(path).read())
    if m:
        groups.setdefault(m.group(1), []).append((float(m.group(3)), float(m.group(2))))
for k in sorted(groups):
    a = [v[0] for v in groups[k]]
    h = [v[1] for v in groups[k]]
    print(f"SUMMARY {k}: angle mean {statistics.mean(a):.1f} degrees (range {min(a):.1f} to "
          f"{max(a):.1f}), height mean {1000 * statistics.mean(h):.1f} mm (range "
          f"{1000 * min(h):.1f} to {1000 * max(h):.1f}), {len(a)} pours")
PY
