#!/usr/bin/env python3
"""Angle of repose of a heap from a LAMMPS dump (id type x y radius): the top of the heap in
columns one disc wide, and a straight line fitted to each flank between 20% and 80% of the
heap's height (and above 1.5 diameters, so that single discs lying on the floor do not count).
Prints RESULT lines with both flanks and their mean; with --expect LO HI it fails unless both
flanks lie between LO and HI degrees, with --min-height H unless the heap is H high."""
import math
import sys


def read_dump(path):
    with open(path) as f:
        lines = f.read().splitlines()
    k = next(i for i, l in enumerate(lines) if l.startswith("ITEM: ATOMS"))
    cols = lines[k].split()[2:]
    rows = [dict(zip(cols, map(float, l.split()))) for l in lines[k + 1:] if l.strip()]
    return rows


def fit_slope(xs, ys):
    n = len(xs)
    mx, my = sum(xs) / n, sum(ys) / n
    sxx = sum((x - mx) ** 2 for x in xs)
    return sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sxx


def main(path, label, expect=None, min_height=None):
    discs = read_dump(path)
    d = 2 * max(p["radius"] for p in discs)
    top = {}
    for p in discs:
        col = math.floor(p["x"] / d)
        top[col] = max(top.get(col, 0.0), p["y"] + p["radius"])
    cols = sorted(top)
    H = max(top.values())
    peak = max(cols, key=lambda c: top[c])
    angles = []
    for side in (-1, 1):
        xs, ys = [], []
        for c in cols:
            if (c - peak) * side <= 0:
                continue
            if max(0.2 * H, 1.5 * d) < top[c] < 0.8 * H:
                xs.append((c + 0.5) * d)
                ys.append(top[c])
        if len(xs) < 3:
            print(f"angle.py: too few columns on the {'left' if side < 0 else 'right'} flank")
            return 1
        angles.append(math.degrees(math.atan(abs(fit_slope(xs, ys)))))
    mean = 0.5 * (angles[0] + angles[1])
    print(f"RESULT repose {label}: {len(discs)} discs, height {H:.4g} m, angle left "
          f"{angles[0]:.1f} right {angles[1]:.1f} mean {mean:.1f} degrees")
    if min_height and H < min_height:
        print(f"angle.py: the heap is {H:.4g} m high, less than {min_height}")
        return 1
    if expect and not (expect[0] <= angles[0] <= expect[1] and expect[0] <= angles[1] <= expect[1]):
        print(f"angle.py: a flank outside {expect[0]} to {expect[1]} degrees")
        return 1
    return 0


if __name__ == "__main__":
    args = sys.argv[1:]
    expect = min_height = None
    if "--expect" in args:
        k = args.index("--expect")
        expect = (float(args[k + 1]), float(args[k + 2]))
        del args[k:k + 3]
    if "--min-height" in args:
        k = args.index("--min-height")
        min_height = float(args[k + 1])
        del args[k:k + 2]
    if not args:
        print("usage: angle.py DUMP [label] [--expect LO HI] [--min-height H]")
        sys.exit(2)
    sys.exit(main(args[0], args[1] if len(args) > 1 else args[0], expect, min_height))
