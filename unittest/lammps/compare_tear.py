#!/usr/bin/env python3
"""Checks the torn-patch runs (tear.lmp): in every run, the bonds broken by the tear equal the
bonded pairs across the cut (counted here by brute force from the positions before the tear:
pairs closer than the diameter), and none is lost without breaking (compute pair entry 10)."""
import itertools
import re
import sys

DIAMETER = 0.02


def read_dump(path):
    with open(path) as f:
        lines = f.read().splitlines()
    head = lines.index("ITEM: ATOMS id x y")
    return [(float(w[1]), float(w[2])) for w in (l.split() for l in lines[head + 1:])]


def main():
    out, runs = sys.argv[1], sys.argv[2:]
    failed = False
    for run in runs:
        with open(f"{out}/{run}.log") as f:
            m = re.findall(r"^RESULT cut (\S+) contacts (\S+) broken before (\S+) after (\S+) "
                           r"lost (\S+)", f.read(), re.M)
        if not m:
            print(f"{run}: no RESULT line")
            failed = True
            continue
        cut, contacts, before, after, lost = (float(v) for v in m[-1])
        pos = read_dump(f"{out}/{run}.dump")
        across = sum(1 for a, b in itertools.combinations(pos, 2)
                     if (a[0] < cut) != (b[0] < cut)
                     and (a[0] - b[0]) ** 2 + (a[1] - b[1]) ** 2 < DIAMETER ** 2)
        print(f"{run}: bonds across the cut {across}, broken by the tear {after - before:g}, "
              f"lost {lost:g}, contacts left {contacts:g}")
        if across == 0 or after - before != across or lost != 0:
            failed = True
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
