#!/usr/bin/env python3
"""Compares the bonded-cluster runs (cluster.lmp) on several rank counts and newton settings:
final unwrapped positions within 1e-10 of the box length, the same contact and broken-bond
counts, and no bond lost without breaking (compute pair entry 10) in any run."""
import re
import sys

BOX = 0.2


def read_dump(path):
    with open(path) as f:
        lines = f.read().splitlines()
    head = lines.index("ITEM: ATOMS id xu yu vx vy omegaz")
    return {int(w[0]): (float(w[1]), float(w[2])) for w in (l.split() for l in lines[head + 1:])}


def read_result(path):
    with open(path) as f:
        m = re.findall(r"^RESULT contacts (\S+) broken (\S+) lost (\S+)", f.read(), re.M)
    if not m:
        sys.exit(f"{path}: no RESULT line")
    return tuple(float(v) for v in m[-1])


def main():
    out, ranks = sys.argv[1], sys.argv[2:]
    ref = read_dump(f"{out}/{ranks[0]}.dump")
    ref_counts = read_result(f"{out}/{ranks[0]}.log")
    worst, failed = 0.0, False
    if ref_counts[2] != 0:
        print(f"{ranks[0]}: {ref_counts[2]} bonds lost without breaking")
        failed = True
    for np in ranks[1:]:
        run = read_dump(f"{out}/{np}.dump")
        if set(run) != set(ref):
            print(f"{np}: atom ids differ")
            failed = True
            continue
        diff = max(max(abs(a - b) for a, b in zip(ref[i], run[i])) for i in ref) / BOX
        counts = read_result(f"{out}/{np}.log")
        print(f"{np}: max position difference {diff:.3e} of the box; "
              f"contacts/broken {counts} vs {ref_counts}")
        worst = max(worst, diff)
        if diff > 1e-10 or counts != ref_counts or counts[2] != 0:
            failed = True
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
