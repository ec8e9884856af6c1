#!/usr/bin/env python3
"""The bonded strip of examples/tension at two sizes, 1 and 10 times (discs, formation overlap,
load time, damping and room above all scaled): with the modulus form of sandstone.plane
(kn = E / (r_i + r_j)) the effective Young's modulus and the tensile strength (the peak stress
of a pull past failure) are the same within 2%.
  scale_tension.py LMP"""
import re
import subprocess
import sys
import tempfile

lmp = sys.argv[1]
deck = sys.argv[2]

def run(scale, extra):
    args = [lmp, "-in", deck, "-log", "none", "-nocite", "-echo", "none", "-var", "images", "no"]
    for name, value in [("d", 0.01), ("overlap", 2e-6), ("gamma", 20.0), ("ytop", 0.01)]:
        args += ["-var", name, repr(value * scale)]
    args += ["-var", "kn", repr(1e12 / scale)]    # for the lattice formula line only
    for name, (value, scaled) in extra.items():
        args += ["-var", name, repr(value * scale if scaled else value)]
    with tempfile.TemporaryDirectory() as tmp:
        return subprocess.run(args, cwd=tmp, capture_output=True, text=True, timeout=600).stdout


def measure(pattern, what, extra):
    values = {}
    for scale in (1, 10):
        out = run(scale, extra)
        m = re.search(pattern, out)
        if not m:
            sys.exit(f"scale {scale}: no {what} RESULT line\n{out[-2000:]}")
        values[scale] = float(m.group(1))
        print(f"scale {scale}: {what} {values[scale]:.10g} Pa")
    ratio = values[10] / values[1]
    print(f"{what}, ratio 10x / 1x: {ratio:.10g}")
    return abs(ratio - 1) <= 0.02


# the modulus of the elastic pull (the deck's default strain), time scaled with the size
ok_modulus = measure(r"RESULT tension: .*Young modulus (\S+) Pa", "Young modulus",
                     {"tload": (0.01, True)})
# the strength: the same strip pulled past its peak (docs/calibration.md), the stress the
# packing carries at most
ok_strength = measure(r"RESULT tension peak: stress (\S+) Pa", "tensile strength",
                      {"tload": (0.075, True), "strain": (3e-4, False), "hold": (0, False)})
if not ok_modulus:
    print("FAILED: the modulus depends on the size of the discs")
if not ok_strength:
    print("FAILED: the strength depends on the size of the discs")
sys.exit(0 if ok_modulus and ok_strength else 1)
