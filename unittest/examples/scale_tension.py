#!/usr/bin/env python3
"""The bonded strip of examples/tension at two sizes, 1 and 10 times (discs, formation overlap,
load time, damping and room above all scaled): with the modulus form of sandstone.plane
(kn = E / (r_i + r_j)) the effective Young's modulus is the same within 2%.
  scale_tension.py LMP"""
import re
import subprocess
import sys
import tempfile

lmp = sys.argv[1]
deck = sys.argv[2]
moduli = {}
for scale in (1, 10):
    args = [lmp, "-in", deck, "-log", "none", "-nocite", "-echo", "none", "-var", "images", "no"]
    for name, value in [("d", 0.01), ("overlap", 2e-6), ("tload", 0.01), ("gamma", 20.0),
                        ("ytop", 0.01)]:
        args += ["-var", name, repr(value * scale)]
    args += ["-var", "kn", repr(1e12 / scale)]    # for the lattice formula line only
    with tempfile.TemporaryDirectory() as tmp:
        out = subprocess.run(args, cwd=tmp, capture_output=True, text=True, timeout=600).stdout
    m = re.search(r"Young modulus (\S+) Pa", out)
    if not m:
        sys.exit(f"scale {scale}: no RESULT line\n{out[-2000:]}")
    moduli[scale] = float(m.group(1))
    print(f"scale {scale}: Young modulus {moduli[scale]:.10g} Pa")
ratio = moduli[10] / moduli[1]
print(f"ratio 10x / 1x: {ratio:.10g}")
if abs(ratio - 1) > 0.02:
    print("FAILED: the modulus depends on the size of the discs")
    sys.exit(1)
