#!/usr/bin/env python3
"""Checks a material file written by tools/calibrate.py on its own runs of examples/tension:
the gauge Young's modulus and Poisson ratio of an elastic pull and the peak stress of a pull to
failure are within 5% of the targets. It reads only the .plane file (its LAMMPS header and the
modulus line), never the tool's report, and runs the deck at its own settings (the deck's
defaults for the elastic run; a pull at a strain rate of its own choosing for the strength).
  check_calibration.py LMP DECK PLANE --E E --nu NU --strength S [--nx N]"""
import argparse
import os
import re
import subprocess
import sys
import tempfile

ap = argparse.ArgumentParser()
ap.add_argument("lmp")
ap.add_argument("deck")
ap.add_argument("plane")
ap.add_argument("--E", type=float, required=True)
ap.add_argument("--nu", type=float, required=True)
ap.add_argument("--strength", type=float, required=True)
ap.add_argument("--nx", type=int, default=40)
a = ap.parse_args()

lines = open(a.plane).read().splitlines()
failed = []
if not re.match(r"# DATE: \S+ UNITS: si\b", lines[0]):
    failed.append(f"first line is not LAMMPS's header with UNITS: si: {lines[0]!r}")
material = [l.split() for l in lines if l and not l.startswith("#")
            and len(l.split()) > 2 and l.split()[0] == l.split()[1] and l.split()[2] == "modulus"]
if len(material) != 1:
    sys.exit(f"FAILED: expected one 'name name modulus ...' line in {a.plane}")
name = material[0][0]
print(f"material {name}: {' '.join(material[0][2:])}")


def run(extra):
    with tempfile.TemporaryDirectory() as tmp:
        cmd = [a.lmp, "-in", a.deck, "-log", "none", "-echo", "none", "-nocite", "-var", "images",
               "no", "-var", "plane", os.path.abspath(a.plane), "-var", "material", name,
               "-var", "nx", str(a.nx)] + extra
        p = subprocess.run(cmd, cwd=tmp, capture_output=True, text=True, timeout=600)
    if p.returncode != 0 or "ERROR" in p.stdout:
        sys.exit(f"FAILED: LAMMPS: {p.stdout[-1500:]}{p.stderr[-500:]}")
    return p.stdout


out = run([])    # the deck as it is: strain 2e-5 in 0.01 s, 6000 steps of settling
g = re.search(r"RESULT tension gauge: .*Poisson ratio (\S+), Young modulus (\S+) Pa", out)
b = re.search(r"RESULT tension: .*broken bonds (\S+)", out)
E, nu = float(g.group(2)), float(g.group(1))
print(f"elastic: Young modulus {E:.6g} Pa (target {a.E:g}, {E / a.E - 1:+.3%}), Poisson ratio "
      f"{nu:.5f} (target {a.nu:g}, {nu / a.nu - 1:+.3%}), broken bonds {b.group(1)}")
# to failure: 8 times the target's elastic failure strain in 0.08 s, stopped past the peak
strain = 8 * a.strength / a.E
out = run(["-var", "strain", repr(strain), "-var", "tload", "0.08", "-var", "hold", "0",
           "-var", "stop", "yes"])
p = re.search(r"RESULT tension peak: stress (\S+) Pa", out)
peak = float(p.group(1))
print(f"strength: peak stress {peak:.6g} Pa (target {a.strength:g}, {peak / a.strength - 1:+.3%})")
for what, value, target in (("Young modulus", E, a.E), ("Poisson ratio", nu, a.nu),
                            ("tensile strength", peak, a.strength)):
    if abs(value / target - 1) > 0.05:
        failed.append(f"{what} {value:.6g} is more than 5% from the target {target:g}")
if float(b.group(1)) != 0:
    failed.append("bonds broke in the elastic run")
if "Fix halt condition" not in out:
    failed.append("the strip did not fail (no drop below half the peak) in the strength run")
for f in failed:
    print(f"FAILED: {f}")
sys.exit(1 if failed else 0)
